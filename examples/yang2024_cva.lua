-- The valve-controlled actuator (CVA) prototype of Yang et al. 2024: a
-- 28 MPa central supply, 10 m pressure and return lines with their fittings,
-- a nozzle-flapper class servo valve and a double-rod cylinder (Tables 1 and
-- 10).  Its procedures run the paper's five load-spectrum tests (Table 3,
-- load amplitudes x 10: doc/papers.md) and four velocity steps (Table 4), and
-- report the power flow -- predictions; the paper's result tables are withheld.
--
--   ehalab test examples/yang2024_cva.lua
--   local yang = require "yang2024_cva"      yang.actuator, yang.with_edp, ...
local eha = require "ehalab"
local test = require "ehalab.test"

local A = 0.00377              -- m^2, Table 1 A_p (Table 10: 80 mm piston, 40 mm rods)
local LPM = 1e-3 / 60
local K_q = 8 * LPM / 1e-3     -- m^2/s, Table 1: 8 L/min/mm
local K_v = 0.5e-3             -- m/V, Table 1: 0.5 mm/V
local p_s = 28e6               -- Pa, 2.1: "a constant-pressure oil source ... 28 MPa"
local K_loop = 80              -- 1/s, the position loop gain (see control below)

local function line(d, da)
  -- Table 1: 10 m, d_p, xi_1 = 0.14 per elbow (k_h2 = 6 elbows), adaptors
  -- d_a with xi_2 = 0.42 and xi_3 = 3.16 (k_h3 = 4), one filter (k_h4 = 1);
  -- Table 1 gives the counts for the pressure side only: the return side is
  -- taken the same.  The filter law is not given: 1 bar at 24 L/min, a
  -- typical high-pressure element at its rated flow.
  return eha.line { length = "10 m", diameter = d, n_elbows = 6, xi_elbow = 0.14,
                    n_adaptors = 4, adaptor_diameter = da, xi_contraction = 0.42, xi_expansion = 3.16,
                    n_filters = 1, filter_dp = "1 bar", filter_flow = "24 L/min" }
end

local function build(opts)
  opts = opts or {}
  local supply = eha.supply.constant { pressure = p_s }
  if opts.edp then
    -- 4.3: the gearbox-driven EDP, a pressure-compensated pump at 28 MPa,
    -- 85 % overall and 95 % volumetric efficiency; 30 L/min (chosen), above
    -- the valve's 24 L/min so that the compensator never limits one actuator
    supply = eha.supply.compensated { p_set = p_s, q_max = "30 L/min", efficiency = 0.85, volumetric_efficiency = 0.95 }
  end
  return eha.actuator {
    architecture = "cva",
    -- Table 1: beta_e = 1.6e9 Pa, rho = 840 kg/m^3, nu = 13.928 mm^2/s at
    -- 40 degC, which the viscosity table (Yang Table 22) gives at 40 degC
    fluid = eha.fluid { bulk_modulus = "1.6e9 Pa", density = "840 kg/m3", temperature = "40 degC" },
    supply = supply,
    pressure_line = line("10 mm", "6 mm"),     -- Table 1 d_p1, d_a1
    return_line = line("16 mm", "9.6 mm"),     -- Table 1 d_p2, d_a2
    valve = eha.servovalve.orifice {
      command_gain = K_v,
      -- stroke not given: 6 mm makes the valve rated 24 L/min at 70 bar
      -- (Table 1) have Table 1's K_q = 8 L/min/mm at 28 MPa:
      -- 24 L/min sqrt(280/70) / 6 mm = 8 L/min/mm
      stroke = "6 mm", rated_flow = "24 L/min", rated_dp = "70 bar",
      leak_flow = "0.5 L/min", leak_dp = "100 bar",     -- Table 1: 0.5 L/min @ 100 bar
      time_constant = "3 ms",   -- Table 1: step time <= 10 ms, i.e. ~3 time constants
    },
    cylinder = eha.cylinder {
      area = A, stroke = "120 mm",                       -- Table 1: +-60 mm
      -- Table 1 V_t = 5.28e-4 m^3: less the 4.52e-4 m^3 swept, per side
      dead_volume = (5.28e-4 - A * 0.12) / 2, line_volume = 0,
      leakage = "4e-14 m^3/(Pa*s)",                      -- Table 1 C_ip; C_ep = 0
      -- Table 10: start pressure <= 0.1 MPa: break-away 377 N (as the EHA);
      -- viscous 4000 N s/m: 200 N at 50 mm/s, which gives the hydraulic mode
      -- (~4900 rad/s) a damping ratio of ~0.06 (Yang's K_c alone, ~1e-5,
      -- would leave no useful P gain stable, K < 2 zeta_h w_h)
      friction = eha.friction.coulomb { coulomb = "300 N", breakaway = "377 N", viscous = "4000 N*s/m" },
    },
    load = { mass = "7.2 kg" },                          -- Table 1 m_t
    reservoir = eha.reservoir { pressure = "0.35 MPa" }, -- not given: an aircraft bootstrap reservoir's 3-5 bar
    -- Position PI to the valve command (Table 5's gains have no units):
    -- K_loop = voltage_gain K_v K_q / A = 80 1/s, as the EHA example, far
    -- below the hydraulic mode's stability limit 2 zeta_h w_h ~ 590 1/s
    -- deadband: the position sensor's accuracy (Table 10: 0.05 mm), as the EHA
    control = eha.control.pi { kp = 1, ki = 5, voltage_gain = K_loop * A / (K_v * K_q), deadband = "0.05 mm" },
  }
end

-- The calibrated set: examples/yang2024_calibration.lua fits the parameters
-- the paper does not give (the valve's real leakage and time constant, the
-- line filters) to condition (a) and writes them to yang2024_calibrated.lua;
-- (b)-(e) are predictions.
local have_cal, cal = pcall(require, "yang2024_calibrated")
local function calibrated(a) return have_cal and a:with(cal.cva) or a end
local uncalibrated = build()
local act = calibrated(uncalibrated)
local with_edp = calibrated(build { edp = true })

-- the paper's tests, shared with the other prototype's example
local yt = require "yang2024_tests"
local tests, steps = yt.spectrum, yt.steps

local function spectrum(c, a)
  local w, T = 2 * math.pi * c.f, 1 / c.f
  local r, msg = (a or act):run {
    command = eha.signal.sine { amplitude = c.x0, frequency = c.f },
    load = function(t) return c.F0 * math.cos(w * t) end,
    duration = 3 * T, dt = T / 2000,
  }
  return r, msg, T
end

-- the open-loop valve command for velocity v against the load pressure F/A:
-- the orifice flow falls as sqrt((p_s - p_L)/p_s) (the lines and the
-- return side take a little more: that is in the result)
local function valve_command(v, F)
  if v == 0 then return 0 end
  return A * v / (K_q * math.sqrt(1 - F / A / p_s)) / K_v
end

local function velocity_step(s, a)
  return (a or act):run {
    mode = "open", command = eha.signal.step { from = valve_command(s.v0, s.F), to = valve_command(s.v1, s.F), at = yt.step_at },
    load = function(t, x, v) return s.F end,
    duration = "0.4 s", dt = "0.1 ms",
  }
end

-- the means a load-spectrum test reports, over the two periods after the
-- first; valve_inlet: the hydraulic power into port P, what Yang's
-- prototype measured (Table 13)
local function spectrum_means(r, T)
  local function m(name) return r:mean(name, T, 3 * T) end
  local supply, pline = m("P_supply"), m("P_pressure_line")
  return {
    input = supply, output = m("P_load"), valve_inlet = supply - pline,
    lines = pline + m("P_return_line"), throttling = m("P_valve_throttling"), valve_leak = m("P_valve_leakage"),
    cylinder = m("P_cylinder_leakage"), friction = m("P_friction"), reservoir = m("P_reservoir"),
  }
end

local M = { actuator = act, uncalibrated = uncalibrated, calibrated = have_cal, with_edp = with_edp, build = build,
            tests = tests, steps = steps, spectrum = spectrum, spectrum_means = spectrum_means,
            velocity_step = velocity_step, area = A }
if ... == "yang2024_cva" then return M end

-- ------------------------------------------------------------ procedures

test.procedure("Yang 2024 CVA: five load-spectrum tests (Table 3, loads x 10)", function(t)
  print(have_cal and "calibrated to condition (a): examples/yang2024_calibrated.lua" or "not calibrated")
  local rows = {}
  for _, c in ipairs(tests) do
    local r, msg, T = spectrum(c)
    t:truth("CVA-LS-RUN-" .. c.id, "load spectrum (" .. c.id .. ") simulated", r ~= nil, msg)
    if not r then return end
    local err = yt.tracking_error(r, 2 * T)
    local w = 2 * math.pi * c.f
    local lag = w / math.sqrt(w * w + K_loop * K_loop)   -- the first-order loop's |e/x|
    t:max("CVA-LS-TRK-" .. c.id, "tracking error, test (" .. c.id .. ")", err / c.x0, 1.5 * lag + 0.02)
    t:max("CVA-LS-BAL-" .. c.id, "energy balance residual, test (" .. c.id .. ")", math.abs(r.balance.relative), 1e-4)
    local m = spectrum_means(r, T)
    -- mean(F v) of the motion the rod made: F0 a_v sin(phi_v) / 2 (see the EHA example)
    local a_v, phi = r:harmonic("v", c.f, T)
    local P_expect = 0.5 * c.F0 * a_v * math.sin(phi)
    t:near("CVA-LS-POUT-" .. c.id, "mean output power against F0 a_v sin(phi_v)/2, test (" .. c.id .. ")",
           m.output, P_expect, 0.01 * P_expect)
    -- the table is complete: supply + reservoir = output + the listed losses
    local listed = m.output + m.lines + m.throttling + m.valve_leak + m.cylinder + m.friction
    t:near("CVA-LS-SUM-" .. c.id, "supply + reservoir = output + the listed losses, test (" .. c.id .. ") (W)",
           m.input + m.reservoir, listed, 0.01 * m.input)
    rows[#rows + 1] = { c.id, m.input, m.output, m.lines, m.throttling, m.valve_leak, m.cylinder + m.friction }
  end
  print("load-spectrum tests, mean over two periods (predictions):")
  print("test  P_supply    P_out     lines     throttling  valve leak  cylinder  efficiency")
  for _, w in ipairs(rows) do
    print(string.format("(%s)   %7.1f W  %7.1f W  %6.1f W  %8.1f W  %8.1f W  %6.1f W  %6.1f %%",
      w[1], w[2], w[3], w[4], w[5], w[6], w[7], 100 * w[3] / w[2]))
  end
  -- the engine-driven pump behind the same actuator (4.3): 85 % more to pay
  local r = assert(spectrum(tests[1], with_edp))
  local T = 1 / tests[1].f
  local P_shaft, P_out = r:mean("P_supply", T, 3 * T), r:mean("P_load", T, 3 * T)
  t:max("CVA-EDP-BAL", "energy balance with the EDP, test (a)", math.abs(r.balance.relative), 1e-4)
  print(string.format("with the EDP (85 %%), test (a): %.1f W at the pump shaft, efficiency %.1f %%",
    P_shaft, 100 * P_out / P_shaft))
end)

test.procedure("Yang 2024 CVA: four open-loop velocity steps (Table 4)", function(t)
  print("velocity steps (predictions): response time = " .. yt.response_definition)
  for _, s in ipairs(steps) do
    local r, msg = velocity_step(s)
    t:truth("CVA-VS-RUN-" .. s.id, "velocity step (" .. s.id .. ") simulated", r ~= nil, msg)
    if not r then return end
    local v_end = r:final("v")
    local t_resp = yt.response_time(r)
    -- what the open-loop command gives at the end: the valve's flow into A
    -- less the cylinder's leakage, over the area (the command was sized for
    -- the load pressure; the lines and the return side take the rest)
    -- means over the last 0.1 s: a rod creeping in stick-slip has no steady
    -- velocity, only a mean one
    local t1 = r:final("t")
    local v_mean = (r:final("x") - r:value("x", t1 - 0.1)) / 0.1
    local v_implied = (r:mean("q_valve_A", t1 - 0.1, t1) - r:mean("q_cyl_leak", t1 - 0.1, t1)) / A
    t:near("CVA-VS-V-" .. s.id, "mean terminal velocity against the valve's flow less leakage, step (" .. s.id .. ")",
           v_mean, v_implied, 0.01 * math.max(s.v0, s.v1))
    t:max("CVA-VS-BAL-" .. s.id, "energy balance residual, step (" .. s.id .. ")", math.abs(r.balance.relative), 1e-4)
    t:truth("CVA-VS-RISE-" .. s.id, "velocity step (" .. s.id .. ") has a response time", t_resp ~= nil)
    print(string.format("(%s) %2.0f -> %2.0f mm/s against %3.0f kN: reached %.2f mm/s, response %.1f ms, %.0f W from the supply",
      s.id, s.v0 * 1e3, s.v1 * 1e3, s.F / 1e3, v_end * 1e3, t_resp and t_resp * 1e3 or -1, r:final("P_supply")))
  end
end)

return M
