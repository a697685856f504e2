-- The EHA prototype of Yang et al. 2024 (CVA vs EHA): a PMSM with vector
-- control drives a 2.1 mL/rev external gear pump in a closed circuit with a
-- double-rod cylinder (Tables 2 and 11).  Its procedures run the paper's
-- five load-spectrum tests (Table 3, with the load amplitudes read ten times
-- larger: doc/papers.md) and its four velocity steps (Table 4), and report the
-- power flow -- predictions; the paper's result tables are withheld.
--
--   ehalab test examples/yang2024_eha.lua
--   local yang = require "yang2024_eha"        yang.actuator, yang.tests, yang.steps
local eha = require "ehalab"
local test = require "ehalab.test"

local A = 0.00377          -- m^2, Table 2 A_p: piston 80 mm, rod 40 mm both sides (Table 11)
local D = 2.1e-6 / (2 * math.pi)   -- m^3/rad, Table 2 D_p = 2.1 mL/r
local K_v = 80             -- 1/s, the position loop gain (see control below)

local uncalibrated = eha.actuator {
  architecture = "fpvs",
  -- Table 2: beta_e = 1.6e9 Pa, rho = 840 kg/m^3, mu = 0.012 N s/m^2.  The
  -- viscosity comes from Yang Table 22 at the oil temperature; at 40 degC it
  -- is 13.928 mm^2/s x 840 kg/m^3 = 0.0117 Pa s, Table 2's 0.012.
  fluid = eha.fluid { bulk_modulus = "1.6e9 Pa", density = "840 kg/m3", temperature = "40 degC" },
  motor = eha.motor.pmsm {
    pole_pairs = 4,                    -- Table 2 rho = 4 ("four pairs of poles", before eq. 31)
    resistance = "0.53 Ohm",           -- Table 2 R_m
    inductance_d = "2.9 mH",           -- Table 2 prints 2.9 H: read mH (doc/papers.md)
    inductance_q = "2.9 mH",
    -- Table 2's psi_f = 0.01235 Wb, K_m = 0.868 N m/A and C_fm = 31.1 disagree
    -- (doc/papers.md, "Yang 2024").  Kept: C_fm = 31.1 read as V/krpm line-line rms, the way
    -- servo motor data sheets give the back-EMF constant; it gives
    -- psi_f = 31.1/1000 * 60/(2 pi) * sqrt(2/3) / p = 0.0606 Wb and
    -- K_t = 1.5 p psi_f = 0.364 N m/A: 10 N m (Table 11) at 27.5 A, and a
    -- back-EMF of 264 V line-line peak at 6000 rpm, within the 323 V bus.
    -- 0.01235 Wb would need 135 A for 10 N m; 0.868 N m/A could not pass
    -- 3100 rpm on this bus (src/model/motor_pmsm.h).
    flux_linkage = 31.1 / 1000 * 60 / (2 * math.pi) * math.sqrt(2 / 3) / 4,
    inertia = "3.3e-4 kg*m^2",         -- Table 2 J (motor and pump)
    bus_voltage = "323.3 V",           -- Table 2 u_m
    iron_mass = "2.24 kg",             -- Table 2 G_F; K_a = 0.519 and p_1.0/50 = 1.059 W/kg are the defaults (Table 2)
    -- not given (doc/papers.md): B = 1.5 T, a stator tooth flux density of
    -- silicon steel with surface magnets at i_d = 0; E_onoff = 0.5 mJ, a
    -- 600 V IGBT switching ~20 A at ~300 V (the 10 kW driver of Table 11)
    flux_density = 1.5, switch_energy = "0.5 mJ",
    switches = 6, switching_frequency = "10 kHz", v_ce = "1.8 V", v_diode = "1.3 V",   -- Table 2 n_s, f_d, V_ce, V_diode
  },
  pump = eha.pump.gear {
    displacement = "2.1 cm3/rev", teeth = 11, module = "2 mm", width = "7 mm",   -- Table 2
    r_addendum = "13 mm", r_dedendum = "8.5 mm", r_shaft = "7 mm",              -- Table 2 R_a, R_f, R_z
    tip_thickness = "0.64 mm", teeth_sealing = 2,                                -- Table 2 S_e, Z_0
    theta_h = math.pi / 11, theta_b = 2 * math.pi / 11,                          -- Table 2
    -- the gaps are not given (doc/papers.md): 15 um end face and tips, the films
    -- of a pressure-balanced 28 MPa gear pump; eta_v = 93 % at 28 MPa, 6000 rpm
    gap_axial = "15 um", gap_radial = "15 um",
  },
  cylinder = eha.cylinder {
    area = A, stroke = "120 mm",       -- Table 2: stroke +-60 mm
    -- Table 2 V_t = 6.71e-4 m^3 in all: A x 120 mm = 4.52e-4 m^3 swept, the
    -- other 2.19e-4 m^3 split between the two sides as dead and line volume
    dead_volume = 0, line_volume = (6.71e-4 - A * 0.12) / 2,
    leakage = "4e-14 m^3/(Pa*s)",      -- Table 2 C_ip; C_ep = 0
    -- Table 11: start pressure <= 0.1 MPa: break-away 0.1 MPa x A = 377 N;
    -- sliding 80 % of it; viscous not given, 2 kN s/m (100 N at 50 mm/s)
    friction = eha.friction.coulomb { coulomb = "300 N", breakaway = "377 N", viscous = "2000 N*s/m" },
  },
  load = { mass = "9.7 kg" },          -- Table 2 m_t
  relief = eha.valve.relief { p_open = "28 MPa", q_nom = "12 L/min" },   -- Table 11: pump max pressure 28 MPa, max flow 12 L/min
  -- boost: not described in the paper; a 0.5 MPa reservoir with make-up
  -- check valves keeps both sides above cavitation, as in the EHA study
  check = eha.valve.check { k = 7.5e-7, p_crack = "0.02 MPa" },
  reservoir = eha.reservoir { pressure = "0.5 MPa" },
  -- Position PI to the PMSM speed command.  Table 5's gains have no units
  -- and change with each test; chosen here: K_v = 80 1/s (speed_gain D/A),
  -- a quarter of the speed loop's ~50 Hz (314 rad/s) and far below the
  -- 600 Hz hydraulic mode, and an integral that removes the load-dependent
  -- error within ~0.2 s.
  -- The deadband is the position sensor's accuracy (Table 11: 0.05 mm): a
  -- real controller cannot act on less, and without it the PI and the
  -- speed loop hunt against the 377 N break-away force (stick-slip).
  control = eha.control.pi { kp = 1, ki = 5, speed_gain = K_v * A / D, deadband = "0.05 mm" },
}

-- The calibrated set: examples/yang2024_calibration.lua fits the parameters
-- the paper does not give (gear-pump gaps, iron-loss flux density, switching
-- energy, the drive's current limit and speed gain) to condition (a) and
-- writes them to yang2024_calibrated.lua; (b)-(e) are predictions.
local have_cal, cal = pcall(require, "yang2024_calibrated")
local act = have_cal and uncalibrated:with(cal.eha) or uncalibrated

-- the paper's tests, shared with the other prototype's example
local yt = require "yang2024_tests"
local tests, steps = yt.spectrum, yt.steps

-- one load-spectrum test on actuator a (default: the calibrated one): two
-- periods after one settling period
local function spectrum(t_, a)
  local w = 2 * math.pi * t_.f
  local T = 1 / t_.f
  local r, msg = (a or act):run {
    command = eha.signal.sine { amplitude = t_.x0, frequency = t_.f },
    load = function(t) return t_.F0 * math.cos(w * t) end,
    duration = 3 * T, dt = T / 2000,
  }
  return r, msg, T
end

-- the mean rate of every stored term of the ledger over [T, 3T]
local function stored_rate(r, T)
  local sum = 0
  for _, l in ipairs(r.ledger) do
    if l.kind == "stored" then sum = sum + r:mean("P_" .. l.name, T, 3 * T) end
  end
  return sum
end

-- the means a load-spectrum test reports, over the two periods after the first
local function spectrum_means(r, T)
  local function m(name) return r:mean(name, T, 3 * T) end
  return {
    input = m("P_electrical"), output = m("P_load"),
    pump = m("P_pump_leakage") + m("P_pump_friction"),
    motor = m("P_motor_copper") + m("P_motor_iron"),
    driver = m("P_driver_switching") + m("P_driver_conduction"),
    cylinder = m("P_cylinder_leakage"), friction = m("P_friction"),
    valves = m("P_check_valves") + m("P_relief_valves"),
    stored = stored_rate(r, T),
  }
end

-- open-loop velocity step: the speed command for a velocity is A v / D
-- (the pump's leakage makes the rod a little slower: that is the result)
local function velocity_step(s, a)
  local w0, w1 = A * s.v0 / D, A * s.v1 / D
  return (a or act):run {
    mode = "open", command = eha.signal.step { from = w0, to = w1, at = yt.step_at },
    load = function(t, x, v) return s.F end,
    duration = "1.5 s", dt = "0.1 ms",
  }
end

local M = { actuator = act, uncalibrated = uncalibrated, calibrated = have_cal, tests = tests, steps = steps,
            spectrum = spectrum, spectrum_means = spectrum_means, velocity_step = velocity_step, area = A, displacement = D }
if ... == "yang2024_eha" then return M end

-- ------------------------------------------------------------ procedures

test.procedure("Yang 2024 EHA: five load-spectrum tests (Table 3, loads x 10)", function(t)
  print(have_cal and "calibrated to condition (a): examples/yang2024_calibrated.lua" or "not calibrated")
  local rows = {}
  for _, c in ipairs(tests) do
    local r, msg, T = spectrum(c)
    t:truth("EHA-LS-RUN-" .. c.id, "load spectrum (" .. c.id .. ") simulated", r ~= nil, msg)
    if not r then return end
    -- tracking over the last period against the first-order loop's lag,
    -- |e/x| = w/sqrt(w^2 + K_v^2): 23 % at 3 Hz (the paper notes the EHA's
    -- amplitude and phase lag in (e)); allowed: 1.5 times that plus 2 %
    -- (the calibrated 20 rad/s speed loop cannot follow (e) at all, as the
    -- paper notes of its EHA: that one is a prediction, not a requirement)
    local w = 2 * math.pi * c.f
    local lag = w / math.sqrt(w * w + K_v * K_v)
    local err = yt.tracking_error(r, 2 * T)
    if c.id ~= "e" then
      t:max("EHA-LS-TRK-" .. c.id, "tracking error, test (" .. c.id .. ")", err / c.x0, 1.5 * lag + 0.02)
    else
      t:note(string.format("(e) tracking error %.0f %% of the amplitude: the EHA does not follow (e)", 100 * err / c.x0))
    end
    t:max("EHA-LS-BAL-" .. c.id, "energy balance residual, test (" .. c.id .. ")", math.abs(r.balance.relative), 1e-4)
    local m = spectrum_means(r, T)
    -- the work done on the load by the motion the rod made: with F = F0 cos(w t)
    -- and v's fundamental a sin(w t + phi), mean(F v) = F0 a sin(phi) / 2
    -- over whole periods (the harmonics of v do no mean work against a pure
    -- sine, whatever the rod's drift)
    local a_v, phi = r:harmonic("v", c.f, T)
    local P_expect = 0.5 * c.F0 * a_v * math.sin(phi)
    t:near("EHA-LS-POUT-" .. c.id, "mean output power against F0 a_v sin(phi_v)/2, test (" .. c.id .. ")",
           m.output, P_expect, 0.01 * P_expect)
    -- the table below is complete: the input is the output plus the printed
    -- losses plus what the stored energies (rotor, oil, mass) gained
    local listed = m.output + m.pump + m.motor + m.driver + m.cylinder + m.friction + m.valves + m.stored
    t:near("EHA-LS-SUM-" .. c.id, "input = output + the listed losses + stored, test (" .. c.id .. ") (W)",
           m.input, listed, 0.01 * m.input)
    rows[#rows + 1] = { c.id, m.input, m.output, m.pump, m.motor, m.driver, m.cylinder + m.friction }
  end
  print("load-spectrum tests, mean over two periods (predictions):")
  print("test  P_electrical  P_out     gear pump  motor Cu+Fe  driver  cylinder  efficiency")
  for _, w in ipairs(rows) do
    print(string.format("(%s)   %8.1f W  %7.1f W  %7.1f W  %9.1f W  %5.1f W  %6.1f W  %6.1f %%",
      w[1], w[2], w[3], w[4], w[5], w[6], w[7], 100 * w[3] / w[2]))
  end
end)

test.procedure("Yang 2024 EHA: four open-loop velocity steps (Table 4)", function(t)
  print("velocity steps (predictions): response time = " .. yt.response_definition)
  for _, s in ipairs(steps) do
    local r, msg = velocity_step(s)
    t:truth("EHA-VS-RUN-" .. s.id, "velocity step (" .. s.id .. ") simulated", r ~= nil, msg)
    if not r then return end
    local v_end = r:final("v")
    local t_resp = yt.response_time(r)
    -- what the open-loop command implies: the commanded pump speed's ideal
    -- flow less the pump's and the cylinder's leakage at the final pressure
    -- flow less the pump's and the cylinder's leakage, means over the last
    -- 0.1 s (a rod creeping in stick-slip has only a mean velocity)
    local w1, t1 = A * s.v1 / D, r:final("t")
    local v_mean = (r:final("x") - r:value("x", t1 - 0.1)) / 0.1
    local C_ip = act:spec().cylinder.leakage    -- the actuator's own, not a copy of it
    local v_implied = (D * w1 - r:mean("q_leak", t1 - 0.1, t1) - C_ip * r:mean("dp", t1 - 0.1, t1)) / A
    t:near("EHA-VS-V-" .. s.id, "mean terminal velocity against the command's flow less leakage, step (" .. s.id .. ")",
           v_mean, v_implied, 0.01 * math.max(s.v0, s.v1))
    t:max("EHA-VS-BAL-" .. s.id, "energy balance residual, step (" .. s.id .. ")", math.abs(r.balance.relative), 1e-4)
    t:truth("EHA-VS-RISE-" .. s.id, "velocity step (" .. s.id .. ") has a response time", t_resp ~= nil)
    print(string.format("(%s) %2.0f -> %2.0f mm/s against %3.0f kN: reached %.2f mm/s, response %.1f ms, %.0f W electrical at the end",
      s.id, s.v0 * 1e3, s.v1 * 1e3, s.F / 1e3, v_end * 1e3, t_resp and t_resp * 1e3 or -1, r:final("P_electrical")))
  end
end)

return M
