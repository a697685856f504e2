-- ILLUSTRATIVE COEFFICIENTS, NOT DATA.
--
-- One coefficient set for Frischemeier's weight and dimension regressions
-- (section 4, tables 1 and 2), for ehalab.weight.estimate.  The paper gives
-- the forms and cites the statistics behind them ([14], [18]) but prints no
-- coefficients; these numbers were chosen by hand so that the paper's
-- example (102 kN stall load, 3.9 kW at 80 mm/s, 100 mm stroke, rated by
-- examples/frischemeier_sizing.lua) comes out as an EHA of the 80 kg class
-- with plausible parts: a cylinder with its valve block of about 55 kg, a
-- pump of 3 kg, a motor of about 1 kg/kW of continuous power, an
-- accumulator of about 5 kg and power electronics of about 8 kg.  They are
-- fitted to no actuator; replace them with a regression of real parts
-- before a number from them is used for anything but trying the method.
-- The estimate copies `illustrative` and `label` into its result and its
-- sheet, so that no printed weight loses the mark.
--
--   local coefs = require "frischemeier_weight_example"
--   local est = require("ehalab.weight").estimate(design, coefs, { valves = 6, ... })
--
-- Units: a string carries its own; a plain number is SI (kg, m, m^3, m^3/rad,
-- W, N m).  The power laws' factors are SI numbers for the torque in N m.
return {
  illustrative = true,
  label = "illustrative coefficients, not data (examples/frischemeier_weight_example.lua: chosen by hand for an "
    .. "80 kg-class EHA of 100 kN, fitted to no actuator)",

  cylinder = {
    -- m = k0 + k1 V_H + k2 n_V: end fittings and the valve block's body, 60 kg per litre of stroke
    -- volume (a steel synchronizing cylinder of 20.7 MPa: its walls and the rod through both ends),
    -- 2.5 kg per valve (check, relief, bypass and mode valves with their bores)
    mass = { k0 = "12 kg", k1 = "60 kg/L", k2 = "2.5 kg" },
    -- h = k0 + k1 d_Z (the bore and its walls; the valve block sits at the end), b = k2 + k3 d_Z^2 / h
    -- (the section's area b h grows with the bore's d_Z^2), l = k4 + k5 (x_max - x_min) (piston, glands, end
    -- eyes beyond the stroke)
    size = { k0 = "10 mm", k1 = 1.15, k2 = "25 mm", k3 = 1.2, k4 = "150 mm", k5 = 1.0 },
  },

  pump = {
    -- m = k0 + k1 V_g: a 2.5 cm^3/rev aircraft axial piston pump of about 2.5 kg
    mass = { k0 = "1.2 kg", k1 = "0.5 kg*rev/cm3" },
    -- l_P = (2/3) k0 cbrt(1 + k1 V_g): about 110 mm at 2.7 cm^3/rev; lambda = l_P / sqrt(A_P) = 1.3
    size = { k0 = "90 mm", k1 = "1.8 rev/cm3", lambda = 1.3 },
  },

  motor = {
    -- m = k0 M_nom^k1 (M_nom = P_mot,cont / n_mot,max in N m, m in kg): 4.3 N m at 10 000 rpm (4.5 kW)
    -- gives 4.6 kg, about 1 kg/kW; the torque grows with the rotor's volume, the mass a little slower
    mass = { k0 = 1.25, k1 = 0.9 },
    -- V_mot = k0 M_nom^k1 (m^3): 4.3 N m in about 0.75 L (a 90 mm by 120 mm can); l/d between 0.8 and 2.5
    size = { k0 = 2.0e-4, k1 = 0.9, ld = { 0.8, 2.5 } },
  },

  accumulator = {
    -- m = k0 + k1 A_Acc + k2 V_Acc: the piston and end caps, a finned aluminium casing per square metre
    -- of cooling surface (eq 7), the fluid and its share of the casing per cubic metre
    mass = { k0 = "1 kg", k1 = "12 kg/m^2", k2 = "1200 kg/m^3" },
    -- by its body's volume, l/d between 1 and 4
    size = { ld = { 1, 4 } },
  },

  electronics = {
    -- m = k0 + k1 P_DC,cont: housing and filters, 1.2 kg per kW (EHA-SM only)
    mass = { k0 = "2.5 kg", k1 = "1.2 kg/kW" },
    -- a cuboid by its cooling surface: 5 % of the power lost, 15 W/(m^2 K) over 40 K:
    -- surface = 0.05 / (15 * 40) m^2/W; 60 mm thick, l/b = 1.5
    size = { surface = 0.05 / (15 * 40), thickness = "60 mm", lb = 1.5 },
  },
}
