-- Frischemeier's rating method end to end: the paper's example requirement
-- (section 5.5: stall 102 kN, 3.9 kW at 80 mm/s, a parallel damping
-- cylinder F = k_by v^2) sized as an EHA-SM and as an EHA-SP by eha.design
-- (section 3), each design turned into a simulatable actuator with
-- design:actuator{...}, then tested: steps of 5, 10 and 25 % of half the
-- stop-to-stop stroke (section 2, after the ARP it cites) and the Bode at
-- 2 % of x_max against the -12 dB/decade bound from 4 Hz (Fig 8), with and
-- without the damping cylinder.
--
--   ehalab run examples/frischemeier_sizing.lua --out DIR   the design sheets, the verdicts, DIR/frischemeier_sizing.md
--   ehalab test examples/frischemeier_sizing.lua            the same checks as TAP
--
-- The rating inputs are those of examples/frischemeier_eha_sm.lua and
-- frischemeier_eha_sp.lua, which rate the same requirement by hand; the
-- checks compare the two.
local eha = require "ehalab"
local test = require "ehalab.test"

-- Frischemeier 5.5; p_max 20.7 MPa (3000 psi), the central hydraulics' pressure the EHA replaces
local requirements = { stall = "102 kN", op1 = { power = "3.9 kW", velocity = "80 mm/s" }, p_max = "20.7 MPa",
                       stroke = "0.1 m" }
-- eq 10's leakage: 2 % of the displaced flow, 5 % of the OP1 flow at p_max (a small axial piston pump)
local pump = { leak_speed = 0.02, leak_pressure_share = 0.05 }

local designs = {
  {
    id = "SM", name = "EHA-SM",
    design = eha.design {
      architecture = "fpvs", requirements = requirements,
      pump = { leak_speed = pump.leak_speed, leak_pressure_share = pump.leak_pressure_share, eta_hm = 1 },
      -- 10 000 rpm, OP1 at 90 % of it, the 270 V HVDC bus with the back-EMF at 85 % of it
      motor = { speed_max = "10000 rpm", op1_speed = 0.9, bus_voltage = "270 V", emf_share = 0.85 },
    },
    -- what the rating does not set: the EHA-SM example's choices
    motor = { resistance = "0.08 Ohm", inductance = "0.4 mH", inertia = "3e-4 kg*m^2", viscous = "1e-5 N*m*s",
              friction = "0.02 N*m", breakaway = "0.04 N*m", t_pwm = "0.1 ms", eta_pwm = 0.97, i_max = "60 A" },
    pump = { inertia = "5e-5 kg*m^2", viscous = "2e-5 N*m*s", friction = "0.05 N*m" },
    control = function(d) return eha.control.p { kp = 1, speed_gain = 15 * d.area / d.displacement } end,
  },
  {
    id = "SP", name = "EHA-SP",
    design = eha.design {
      architecture = "vpfs", requirements = requirements,
      pump = { leak_speed = pump.leak_speed, leak_pressure_share = pump.leak_pressure_share, eta_hm = 0.92 },
      -- 400 Hz, 2 pole pairs, s_k = 0.25; S_AC = 1.1 for the motor curve's uncertainty; 10 % more displacement
      motor = { supply_frequency = "400 Hz", pole_pairs = 2, breakdown_slip = 0.25, safety = 1.1, margin = 1.1 },
    },
    motor = { inertia = "6e-4 kg*m^2", stator_efficiency = 0.90 },
    pump = { inertia = "1e-4 kg*m^2", viscous = "3e-5 N*m*s", friction = "0.15 N*m", wn = "157 rad/s", zeta = 0.7,
             stroke_time = "50 ms" },
    control = function(d) return eha.control.p { kp = 1, displacement_gain = 15 * d.area / d.inputs.n_syn } end,
  },
}

-- the parts every design shares (the hand-rated examples' choices, doc/papers.md)
local function parts_of(c, damped)
  return {
    fluid = eha.fluid { bulk_modulus = "1.2e9 Pa" },
    cylinder = { dead_volume = "2e-5 m3", line_volume = "5e-5 m3",
                 friction = eha.friction.coulomb { coulomb = "1 kN", breakaway = "1.5 kN", viscous = "5000 N*s/m" } },
    load = { mass = "1000 kg" },
    motor = c.motor, pump = c.pump,
    relief = eha.valve.relief { p_open = "22 MPa", q_nom = "30 L/min" },
    check = eha.valve.check { k = 7.5e-7, p_crack = "0.2 bar" },
    reservoir = eha.reservoir { pressure = "5 bar" },
    -- the damping cylinder takes 10 % of the OP1 load at 80 mm/s
    damper = damped and eha.damper { coefficient = 0.1 * 48.75e3 / 0.08 ^ 2 } or nil,
    control = c.control,         -- a function of the design: the same K_v = 15 1/s whatever its A and V_g
  }
end
local function build(c, damped) return c.design:actuator(parts_of(c, damped)) end
for _, c in ipairs(designs) do c.parts = parts_of(c, false) end

local half = 0.05                                 -- m: half of the 0.1 m stop-to-stop stroke
local steps = { 0.05, 0.10, 0.25 }                -- shares of half the stroke (section 2)
local bound = { corner = "4 Hz", slope = -12, level = 1 }   -- Fig 8 (see frischemeier_bode.lua for the level)
-- Fig 4 a's band (the paper draws it, gives no numbers): a position loop of K_v = 15 1/s rises 10-90 % in
-- ln 9 / K_v = 0.15 s and settles to 5 % in ln 20 / K_v = 0.2 s; the limits leave the motor lag and the
-- load 50 % on top, 2 % overshoot.  A P loop holds a load with an error, the leakage flow over K_v A
-- (0.06-0.09 mm at 24 kN here): a 5 % band, and 0.1 mm, the position sensor class of such actuators
local band_limits = { rise_time = "0.22 s", overshoot = 2, settling_time = "0.45 s", steady_state_error = "0.1 mm",
                      band = 0.05 }

test.procedure("Frischemeier: sized by eha.design, then simulated", function(t)
  local sm, sp = require "frischemeier_eha_sm", require "frischemeier_eha_sp"
  local report = require "ehalab.report"
  local rep = report.new { name = "frischemeier_sizing", title = "Frischemeier's example sized as EHA-SM and EHA-SP" }
  -- the rating against the hand ratings of the two examples
  local dsm, dsp = designs[1].design, designs[2].design
  t:near("FS-AREA", "A = F0 / p_max (m^2)", dsm.area, 102e3 / 20.7e6, 1e-15)
  t:near("FS-SM-D", "EHA-SM displacement: the example's eq 1 (m^3/rad)", dsm.displacement,
         sm.actuator:spec().pump.displacement, 1e-12 * dsm.displacement)
  t:near("FS-SP-D", "EHA-SP displacement: the example's eq 1 x 1.1 (m^3/rad)", dsp.displacement,
         sp.actuator:spec().pump.displacement, 1e-12 * dsp.displacement)
  -- the example takes eta_vol = A v / (A v + K_Lp p + K_Lin A v); eq 1 with eq 10 gives
  -- (1 - K_Lin) A v / (A v + K_Lp p): the K_Lin share differs by K_Lin^2 = 0.04 %
  t:near("FS-SP-MK", "EHA-SP break-down torque against the example's (N m)", dsp.rating.M_k,
         sp.actuator:spec().motor.breakdown_torque, 1e-3 * dsp.rating.M_k)
  t:near("FS-SM-I0", "EHA-SM current holding the stall load (A), the example's 41 A", dsm.rating.I0, 41.3, 0.5)
  for _, c in ipairs(designs) do
    print(string.format("%s design sheet:", c.name))
    print(c.design:text())
    print("")
    c.design:report(rep, { id = c.id:lower() .. "-design", title = c.name })
    for _, damped in ipairs { false, true } do
      local act = build(c, damped)
      local tag = c.id .. (damped and "-DAMPED" or "")
      local name = c.name .. (damped and ", damping cylinder" or "")
      -- steps of 5, 10, 25 % of half the stroke, unloaded and against half the OP1 load (section 2)
      local runs = t:step_bands(act, { id = "FS-" .. tag, shares = steps, load = "24 kN", limits = band_limits,
                                       duration = "1.5 s" })
      for _, run in ipairs(runs) do
        local m = run.result.metrics
        print(string.format("%s: step %.1f mm%s: rise %.3f s, settling %.3f s, overshoot %.2f %%, error %.4f mm", name,
              run.to * 1e3, run.loaded and " loaded" or "", m.rise_time, m.settling_time or 0 / 0, m.overshoot,
              m.steady_state_error * 1e3))
      end
      -- Fig 4 a: the normalised responses inside the band
      local band = test.step_band(band_limits, 1.5)
      local series = { { label = "band, upper", x = band.t, y = band.hi }, { label = "band, lower", x = band.t, y = band.lo } }
      for _, run in ipairs(runs) do
        if not run.loaded then
          local d = report.series(run.result, { "t", "x" }, { 1, 1 / run.to })
          series[#series + 1] = { label = string.format("%g %% step", 100 * run.share), x = d[1], y = d[2] }
        end
      end
      rep:figure { id = tag:lower() .. "-steps", caption = name .. ": steps of 5, 10, 25 % of half the stroke in the band",
                   plot = { xlabel = "t [s]", panels = { { ylabel = "x / step", series = series } } } }
      -- the Bode at 2 % of x_max against Fig 8's bound
      local b = assert(act:bode { frequencies = { from = "0.1 Hz", to = "30 Hz", n = 13 }, amplitude = 0.02 * half })
      local ok_bound = t:bode_upper("FS-BODE-" .. tag, name .. ": gain within -12 dB/decade from 4 Hz", b, bound)
      print(string.format("%s: Bode bandwidth %.2f Hz, the bound %s", name, b.bandwidth or 0 / 0,
                          ok_bound and "holds" or "is exceeded"))
    end
  end
  -- the trade study (issue 11 item 11): the design pressure from 14 to 35 MPa, both architectures
  local trade_designs = {}
  for _, c in ipairs(designs) do
    trade_designs[#trade_designs + 1] = { name = c.name, spec = c.design.spec, parts = c.parts }
  end
  -- the weight by ILLUSTRATIVE coefficients (chosen by hand, fitted to no actuator: see the file), 6 valves
  local weight = { coefficients = require "frischemeier_weight_example", options = { valves = 6 } }
  local tr = eha.design_trade { designs = trade_designs, pressures = { "14 MPa", "21 MPa", "28 MPa", "35 MPa" },
                                step = { share = 0.1, limits = band_limits }, weight = weight,
                                bode = { amplitude = 0.02 * half, bound = bound, frequencies = { from = "0.5 Hz", to = "20 Hz", n = 7 } } }
  local rows, series = {}, {}
  for _, row in ipairs(tr.rows) do
    t:truth("FS-TRADE-" .. row.name .. "-" .. row.p_max * 1e-6, row.name .. " at " .. row.p_max * 1e-6 .. " MPa sized and tested",
            row.error == nil, row.error)
    rows[#rows + 1] = { row.name, row.p_max * 1e-6, row.area and row.area * 1e4, row.displacement and row.displacement * 2 * math.pi * 1e6,
                        row.power_op1 and row.power_op1 * 1e-3, row.rise_time, row.step_ok == 1 and "ok" or "fails",
                        row.bode_margin_db, row.bode_ok == 1 and "ok" or "fails", row.mass,
                        row.height and row.height * 1e3, row.length and row.length * 1e3 }
  end
  -- the same power at every pressure, a smaller piston and pump: the wet weight falls with p_max (the cylinder's
  -- k1 V_H and the pump's k1 V_g shrink as 1/p_max, the motor's and the electronics' terms stay); a point's mass
  -- from its worker process equals the estimate made here of the same design
  for _, c in ipairs(designs) do
    local prev
    for _, row in ipairs(tr.rows) do
      if row.name == c.name and row.mass then
        if prev then
          t:truth(string.format("FS-TRADE-MASS-%s-%g", c.name, row.p_max * 1e-6), string.format("%s: %.2f kg at %g MPa < %.2f kg at %g MPa",
                  c.name, row.mass, row.p_max * 1e-6, prev.mass, prev.p_max * 1e-6), row.mass < prev.mass)
        end
        prev = row
      end
    end
    local ds = {}
    for k, x in pairs(c.design.spec) do ds[k] = x end
    ds.requirements = {}
    for k, x in pairs(c.design.spec.requirements) do ds.requirements[k] = x end
    ds.requirements.p_max = "21 MPa"
    local here = require("ehalab.weight").estimate(eha.design(ds), weight.coefficients, weight.options)
    for _, row in ipairs(tr.rows) do
      if row.name == c.name and math.abs(row.p_max - 21e6) < 1 then
        t:near("FS-TRADE-MASS-" .. c.name, c.name .. " at 21 MPa: the worker's mass equals the estimate here (kg)",
               row.mass, here.total_mass, 1e-9)
      end
    end
  end
  -- a higher pressure: a smaller piston, and the same 3.9 kW at the rod; A = F0 / p_max exactly at each point
  for _, row in ipairs(tr.rows) do
    if row.area then t:near("FS-TRADE-A-" .. row.name .. "-" .. row.p_max * 1e-6, "trade: A = F0 / p_max (m^2)", row.area,
                            102e3 / row.p_max, 1e-15) end
  end
  print(eha.text_table { header = { "design", "p_max [MPa]", "A [cm^2]", "V_g [cm^3/rev]", "P_OP1 [kW]", "rise [s]", "step",
                                    "Bode margin [dB]", "Bode", "mass [kg]", "height [mm]", "length [mm]" },
                         rows = (function()
                           local out = {}
                           for i, r in ipairs(rows) do
                             out[i] = { r[1], string.format("%.0f", r[2]), string.format("%.2f", r[3] or 0 / 0),
                                        string.format("%.3f", r[4] or 0 / 0), string.format("%.2f", r[5] or 0 / 0),
                                        string.format("%.3f", r[6] or 0 / 0), r[7], string.format("%.2f", r[8] or 0 / 0), r[9],
                                        string.format("%.2f", r[10] or 0 / 0), string.format("%.0f", r[11] or 0 / 0),
                                        string.format("%.0f", r[12] or 0 / 0) }
                           end
                           return out
                         end)() })
  rep:table { id = "trade", caption = "trade study: the design pressure and the architecture",
              header = { "design", "p_max", "area", "displacement", "power at OP1", "rise time", "step", "Bode margin", "Bode",
                         "mass", "height", "length" },
              units = { nil, "MPa", "cm^2", "cm^3/rev", "kW", "s", nil, "dB", nil, "kg", "mm", "mm" },
              format = { nil, "%.0f", "%.2f", "%.3f", "%.2f", "%.3f", nil, "%.2f", nil, "%.2f", "%.0f", "%.0f" }, rows = rows }
  print("# the mass and envelope: " .. weight.coefficients.label)
  local masses = {}
  for _, c in ipairs(designs) do
    local x, y, m = {}, {}, {}
    for _, row in ipairs(tr.rows) do
      if row.name == c.name and row.displacement then
        x[#x + 1], y[#y + 1], m[#x + 1] = row.p_max * 1e-6, row.displacement * 2 * math.pi * 1e6, row.mass
      end
    end
    series[#series + 1] = { label = c.name, x = x, y = y, style = "points" }
    masses[#masses + 1] = { label = c.name, x = x, y = m, style = "points" }
  end
  rep:figure { id = "trade", caption = "the pump displacement and the mass (illustrative coefficients, not data) "
                                       .. "against the design pressure",
               plot = { xlabel = "p_max [MPa]", panels = { { ylabel = "V_g [cm^3/rev]", series = series },
                                                          { ylabel = "mass [kg] (illustrative)", series = masses } } } }
  local md = rep:write()
  t:truth("FS-REPORT", "the design report is written (" .. tostring(md) .. ")", md ~= nil)
end)

-- The continuous rating in time (issue 11 item 6): both designs hold OP1's load for two hours with a lumped
-- oil temperature (eha.thermal.lumped: the ledger's losses heat the actuator, its surface cools it, the
-- viscosity follows; these designs' leakage, Frischemeier's K_Lp p, does not depend on it, so their loss stays
-- constant while the oil thins).  Frischemeier gives no thermal data; the values are chosen and say why:
local heat = {
  mass = 70,              -- kg: the 60-90 kg class of a 100 kN EHA (ehalab.weight's illustrative set gives 63-71 kg)
  c_f = 520,              -- J/(kg K): 67 kg of steel at 460 and 3 kg of oil at 1900, mass-weighted
  alpha_area = 3,         -- W/K: 10 W/(m^2 K), still air and radiation, over about 0.3 m^2 of casing
  env = "55 degC",        -- the hot-day bay temperature of the environmental categories (DO-160 A2: 55 degC)
  fluid_max = "90 degC",  -- a continuous fluid limit kept below the 107 degC of phosphate-ester fluids (seal life)
}
test.procedure("Frischemeier: holding OP1's load for two hours, the oil temperature in time", function(t)
  local thermal = require "ehalab.thermal"
  local T_max = eha.units.si(heat.fluid_max, "K")
  local C, G = heat.mass * heat.c_f, heat.alpha_area
  local rows = {}
  for _, key in ipairs { "sm", "sp" } do
    local c = key == "sm" and designs[1] or designs[2]
    local spec = build(c, false):spec()
    spec.thermal = eha.thermal.lumped { heat_capacity = C, conductance = G, ambient = heat.env, temperature = heat.env }
    local h = eha.actuator(spec):holding { force = "48.75 kN", hold = "7200 s", window = "10 s", dt = "1 s" }
    local r = h.result
    local ts, Ts = r:series("t"), r:series("T_oil")
    local Ps = {}                               -- the loss power: the ledger's loss terms summed
    for k = 1, r.n do Ps[k] = 0 end
    for _, l in ipairs(r.ledger) do
      if l.kind == "loss" then
        local p = r:series("P_" .. l.name)
        for k = 1, r.n do Ps[k] = Ps[k] + p[k] end
      end
    end
    local T0 = Ts[1]
    -- the first time the oil reaches the limit, linear between the samples
    local t_cross
    for k = 2, r.n do
      if Ts[k] >= T_max then t_cross = ts[k - 1] + (T_max - Ts[k - 1]) / (Ts[k] - Ts[k - 1]) * (ts[k] - ts[k - 1]); break end
    end
    -- the loss grows as the oil thins (the leakage): with a constant loss P the lumped body reaches dT after
    -- -C/G ln(1 - G dT / P); the run's crossing lies between the times for its loss after the load's ramp and at the end
    local function reach(P) local a = G * (T_max - T0) / P; return a < 1 and -C / G * math.log(1 - a) or math.huge end
    local P_early, P_end = Ps[11], Ps[r.n]      -- at 10 s (dt = 1 s): after the load's ramp
    local th = thermal.accumulator { duty = { { result = r, name = c.name .. " holding 48.75 kN" } }, c_f = heat.c_f, mass = heat.mass,
                                     theta_env_max = heat.env, theta_fluid_max = heat.fluid_max, alpha_acc = "12 W/(m^2*K)",
                                     kappa_loss = 0.4, alpha_eha = G, area_eha = 1 }
    if t_cross then
      local lo, hi = reach(P_end), reach(P_early)
      local span = math.abs(hi - lo) < 0.5 and string.format("%.0f s", lo) or string.format("%.0f s to %.0f s", lo, hi)
      t:truth("FS-TH-BRACKET-" .. c.id, string.format("%s reaches %s after %.0f s; the closed form at its loss held constant "
              .. "(%.1f W at 10 s, %.1f W at 2 h) gives %s", c.name, heat.fluid_max, t_cross, P_early, P_end, span),
              t_cross >= lo * (1 - 1e-3) and t_cross <= hi * (1 + 1e-3))
      -- eq 6 lets the temperature rise linearly: it reaches the limit first (a conservative rating)
      t:truth("FS-TH-EQ6-" .. c.id, string.format("%s: eq 6 at the run's mean loss reaches it after %.0f s, before the run's %.0f s",
              c.name, th.t_reach, t_cross), th.t_reach <= t_cross)
    else
      t:truth("FS-TH-BRACKET-" .. c.id, string.format("%s stays below %s for 2 h (%.1f degC at the end); a constant loss "
              .. "of %.1f W would reach it after %.0f s", c.name, heat.fluid_max, Ts[r.n] - 273.15, P_end, reach(P_end)),
              reach(P_end) > ts[r.n])
    end
    rows[#rows + 1] = { c.name, P_early, P_end, Ts[r.n] - 273.15, r:value("viscosity", 0) * 1e3, r:final("viscosity") * 1e3,
                        t_cross or 0 / 0, th.t_reach }
  end
  -- Frischemeier's conclusion: the EHA-SP's "main problem is the heat emission of the permanently running
  -- motor and pump even while the actuator is not moving"
  t:truth("FS-TH-SP-HOTTER", string.format("holding, the EHA-SP loses %.0f W, the EHA-SM %.0f W", rows[2][3], rows[1][3]),
          rows[2][3] > 2 * rows[1][3])
  print(eha.text_table { header = { "design", "loss at 10 s [W]", "loss at 2 h [W]", "T at 2 h [degC]", "mu start [mPa s]",
                                    "mu end [mPa s]", "90 degC after [s]", "eq 6: after [s]" },
                         rows = (function()
                           local out = {}
                           for i, r in ipairs(rows) do
                             out[i] = { r[1], string.format("%.1f", r[2]), string.format("%.1f", r[3]), string.format("%.1f", r[4]),
                                        string.format("%.2f", r[5]), string.format("%.2f", r[6]),
                                        r[7] == r[7] and string.format("%.0f", r[7]) or "never", string.format("%.0f", r[8]) }
                           end
                           return out
                         end)() })
end)

-- `ehalab tui examples/frischemeier_sizing.lua` opens both actuators with their designs (the Design screen,
-- key 7, shows the sheet and re-sizes); the list is for the scripts that require this file
return { sm = { actuator = build(designs[1], false), design = designs[1].design },
         sp = { actuator = build(designs[2], false), design = designs[2].design }, designs = designs }
