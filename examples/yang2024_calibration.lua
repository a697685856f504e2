-- Calibration of the two Yang 2024 prototypes on the one rig test the paper
-- releases, condition (a) (examples/yang2024_measured.lua), the way an
-- engineer calibrates a model before predicting the tests it has not seen.
-- Only parameters the paper does not give, or gives inconsistently, are
-- fitted; every other number stays as the examples cite it.  Conditions
-- (b)-(e) are not used here at all: examples/yang2024_study.lua predicts them.
--
--   ehalab run examples/yang2024_calibration.lua fit --out DIR
--
-- fits, prints the before/after tables of (a), term by term, against the
-- paper's model and prototype, and the fit reports (values, residuals,
-- sensitivities), and writes DIR/yang2024_calibrated.lua, the file the Yang
-- examples load (`make calibrate` writes it into examples/).  Without "fit"
-- (`ehalab test`, as make check runs it) it checks that the calibrated set
-- still gives the results the calibration recorded, and prints the tables.
local eha = require "ehalab"
local yeha = require "yang2024_eha"
local ycva = require "yang2024_cva"
local yt = require "yang2024_tests"
local meas = require "yang2024_measured"

local LS, VS = meas.load_spectrum.a, meas.velocity_step.a
local spectrum_a, step_a = yt.spectrum[1], yt.steps[1]
assert(spectrum_a.id == "a" and step_a.id == "a")

-- condition (a) on an EHA: the load spectrum and the velocity step
local function eha_results(a)
  local r, msg, T = yeha.spectrum(spectrum_a, a)
  if not r then error("EHA load spectrum (a): " .. tostring(msg)) end
  local m = yeha.spectrum_means(r, T)
  local rs, msg2 = yeha.velocity_step(step_a, a)
  if not rs then error("EHA velocity step (a): " .. tostring(msg2)) end
  local resp = yt.response_time(rs)
  if not resp then error("EHA velocity step (a): the velocity never reached 90 % of its change") end
  return {
    motor_loss = m.motor + m.driver,          -- Table 7: copper + iron + driver
    pump_loss = m.pump,                       -- Table 7: leakage + viscous friction
    cylinder_loss = m.cylinder,               -- Table 7: leakage (friction apart)
    friction = m.friction,
    output = m.output, input = m.input,
    efficiency_pct = 100 * m.output / m.input,
    response_s = resp,
  }
end

-- condition (a) on a CVA
local function cva_results(a)
  local r, msg, T = ycva.spectrum(spectrum_a, a)
  if not r then error("CVA load spectrum (a): " .. tostring(msg)) end
  local m = ycva.spectrum_means(r, T)
  local rs, msg2 = ycva.velocity_step(step_a, a)
  if not rs then error("CVA velocity step (a): " .. tostring(msg2)) end
  local resp = yt.response_time(rs)
  if not resp then error("CVA velocity step (a): the velocity never reached 90 % of its change") end
  return {
    pipeline_loss = m.lines,                  -- Table 6: along the pipelines
    throttling = m.throttling,                -- Table 6: throttling of the servo valve
    valve_leak = m.valve_leak,                -- not in Table 6 (the paper's model has none)
    cylinder_loss = m.cylinder,
    friction = m.friction,
    output = m.output, input = m.input, valve_inlet = m.valve_inlet,
    -- Table 13 measures the prototype's input at the valve inlet
    efficiency_pct = 100 * m.output / m.valve_inlet,
    response_s = resp,
  }
end

--[[ The EHA's uncertain parameters (doc/papers.md, "Calibration").  As many
  as the data can tell apart, each with the target that sees it:
  pump.gap_axial        Table 2 gives the gear pump's geometry but not its
        gaps.  The end-face gap carries most of a gear pump's leakage
        (leakage ~ gap^3); at (a) the loss rises monotonically with it
        (33 W at 8 um, 55 W at 15 um, 254 W at 30 um), so the pump loss of
        Table 7 fixes it.  5-40 um brackets the films of pressure-balanced
        gear pumps.  The radial gap stays at 15 um: one loss figure cannot
        split the two.
  motor.switch_energy   eqs 32-33 need E_onoff, not given; at (a) it is
        the one motor-loss term free to move (copper 61 W and conduction
        23 W follow from Table 2's R_m, V_ce and V_diode and the current; the
        iron loss of eq. 30 is 9 W at 1.5 T and could give at most ~10 W more
        at 2 T, so the flux density stays at 1.5 T).  0.1-3 mJ per
        transition, the range of 600 V IGBT modules of 10-50 A.
  motor.speed_bandwidth the speed loop's bandwidth, not given (Yang's
        Table 5 is the position loop): it sets the velocity step's rise
        (10.8 ms at 300 rad/s, 30 ms at 50 rad/s, 84 ms at 20 rad/s).
        5-500 rad/s.  Not the current limit, which would also do it (61 ms
        at 15 A): below 24.3 A the motor could not hold the 100 kN of
        Table 4's steps (b) and (d), which the prototype ran; it stays at
        the 10 N m of Table 11 (27.5 A).
  Targets: the paper's own loss split of (a) (Table 7, the only split
  published), the prototype's efficiency (Table 14) and response (Table 17),
  which are what was measured.  Tolerances: 5 % on a loss term (the paper's
  model of its rig, not a measurement), 1 point of efficiency (a power
  analyser's class at these levels), 4 ms on a response (sampling of a
  velocity derived from a position sensor). --]]
local eha_fit = {
  actuator = yeha.uncalibrated,
  parameters = {
    { "pump.gap_axial", lower = "5 um", upper = "40 um" },
    { "motor.switch_energy", lower = "0.1 mJ", upper = "3 mJ" },
    -- start: the geometric middle of the range; above ~100 rad/s the rise is
    -- set by the current limit (10.8 ms at 300 and at 500 rad/s), a flat cost
    -- that gives the optimiser no slope to follow
    { "motor.speed_bandwidth", lower = "5 rad/s", upper = "500 rad/s", start = "50 rad/s" },
  },
  evaluate = eha_results,
  targets = {
    { "motor_loss", LS.eha.model.motor_loss_W, tolerance = 0.05 * LS.eha.model.motor_loss_W },
    { "pump_loss", LS.eha.model.pump_loss_W, tolerance = 0.05 * LS.eha.model.pump_loss_W },
    { "efficiency_pct", LS.eha.prototype.efficiency_pct, tolerance = 1.0 },
    { "response_s", VS.eha.prototype_response_s, tolerance = 0.004 },
  },
  -- Nelder-Mead: the means of runs with stick-slip events are a slightly
  -- rough function of the parameters, which spoils the quadratic and linear
  -- models of BOBYQA and COBYLA (within 80 evaluations they stopped at costs
  -- 76 and 117); the simplex does without them (cost 5.6)
  method = "neldermead",
  max_evaluations = 80,
}

--[[ The CVA's uncertain parameters:
  valve.leak_flow           Table 1 gives the servo valve's leakage as
        0.5 L/min at 100 bar, a catalogue maximum (it would cost ~400 W at
        28 MPa); the prototype's input power (Table 13) leaves room for far
        less, and the paper's own model has none.  0.01-0.5 L/min.
  valve.time_constant       Table 1: step time <= 10 ms, an upper bound;
        1-15 ms.  It sets the velocity step's rise.
  pressure_line.filter_dp   the pressure filter's drop at rated flow, not
        given (Table 1 counts one filter): 0.1-10 bar (a filter element
        bypasses at about 10 bar); with the elbows and adaptors of Table 1 it
        makes the pipeline loss of Table 6.  The return filter stays at 1 bar:
        one loss figure cannot split the two.
  Targets: the prototype's efficiency at the valve inlet (Table 13) and its
  response (Table 16), which were measured, and the pipeline loss of the
  paper's model (Table 6), which was not (the prototype's input is taken at
  the valve inlet, after the lines): 25 % on it, since even a 10 bar filter
  leaves Table 1's layout short of 61.3 W by the steady-flow laws of eqs
  1-10 (the fit's residual says by how much).  The valve's leakage flows
  through the lines too, so a tight pipeline target would buy pipeline loss
  with leakage the prototype's efficiency does not have. --]]
local cva_fit = {
  actuator = ycva.uncalibrated,
  parameters = {
    { "valve.leak_flow", lower = "0.01 L/min", upper = "0.5 L/min" },
    { "valve.time_constant", lower = "1 ms", upper = "15 ms" },
    { "pressure_line.filter_dp", lower = "0.1 bar", upper = "10 bar" },
  },
  evaluate = cva_results,
  targets = {
    { "pipeline_loss", LS.cva.model.pipeline_loss_W, tolerance = 0.25 * LS.cva.model.pipeline_loss_W },
    { "efficiency_pct", LS.cva.prototype.efficiency_pct, tolerance = 1.0 },
    { "response_s", VS.cva.prototype_response_s, tolerance = 0.002 },
  },
  -- COBYLA: the start sits on a bound (the catalogue leakage is the upper
  -- one), and there BOBYQA's and Nelder-Mead's first steps stay on it (they
  -- stopped at costs 86 and 78 with the leakage unchanged); COBYLA's linear
  -- models step off it and reach a cost of 10
  method = "cobyla",
  max_evaluations = 80,
}

-- before/after for (a), term by term, against the paper's model and prototype
local function eha_table(before, after)
  local M, P = LS.eha.model, LS.eha.prototype
  local function row(name, b, a, m, p, unit, fmt)
    fmt = fmt or "%.1f"
    local function f(v) return v and string.format(fmt, v) or "-" end
    return { name, f(b), f(a), f(m), f(p), unit }
  end
  return eha.text_table {
    header = { "EHA, condition (a)", "before", "calibrated", "paper model", "prototype", "" },
    rows = {
      row("motor loss (Cu + Fe + driver)", before.motor_loss, after.motor_loss, M.motor_loss_W, nil, "W"),
      row("gear pump loss (leakage + friction)", before.pump_loss, after.pump_loss, M.pump_loss_W, nil, "W"),
      row("cylinder leakage", before.cylinder_loss, after.cylinder_loss, M.cylinder_leakage_loss_W, nil, "W"),
      row("cylinder friction", before.friction, after.friction, nil, nil, "W"),
      row("output", before.output, after.output, M.output_W, P.output_W, "W"),
      row("input (electrical)", before.input, after.input, M.input_W, P.input_W, "W"),
      row("efficiency", before.efficiency_pct, after.efficiency_pct, M.efficiency_pct, P.efficiency_pct, "%"),
      row("velocity step (a), 10-90 %", before.response_s * 1e3, after.response_s * 1e3,
          VS.eha.model_response_s * 1e3, VS.eha.prototype_response_s * 1e3, "ms"),
    } }
end

local function cva_table(before, after)
  local M, P = LS.cva.model, LS.cva.prototype
  local function row(name, b, a, m, p, unit)
    local function f(v) return v and string.format("%.1f", v) or "-" end
    return { name, f(b), f(a), f(m), f(p), unit }
  end
  return eha.text_table {
    header = { "CVA, condition (a)", "before", "calibrated", "paper model", "prototype", "" },
    rows = {
      row("pipeline loss", before.pipeline_loss, after.pipeline_loss, M.pipeline_loss_W, nil, "W"),
      row("valve throttling", before.throttling, after.throttling, M.valve_throttling_loss_W, nil, "W"),
      row("valve leakage", before.valve_leak, after.valve_leak, nil, nil, "W"),
      row("cylinder leakage", before.cylinder_loss, after.cylinder_loss, M.cylinder_leakage_loss_W, nil, "W"),
      row("cylinder friction", before.friction, after.friction, nil, nil, "W"),
      row("output", before.output, after.output, M.output_W, P.output_W, "W"),
      row("input at the supply", before.input, after.input, M.input_W, nil, "W"),
      row("input at the valve inlet", before.valve_inlet, after.valve_inlet, nil, P.input_W, "W"),
      row("efficiency at the valve inlet", before.efficiency_pct, after.efficiency_pct, nil, P.efficiency_pct, "%"),
      row("efficiency at the supply", 100 * before.output / before.input, 100 * after.output / after.input,
          M.efficiency_pct, nil, "%"),
      row("velocity step (a), 10-90 %", before.response_s * 1e3, after.response_s * 1e3,
          VS.cva.model_response_s * 1e3, VS.cva.prototype_response_s * 1e3, "ms"),
    } }
end

-- the calibrated set as a Lua module: the fitted values in SI, with the
-- provenance of each, and the results of (a) they gave (the regression
-- check of the procedure below)
local function calibrated_module(fits, after)
  local lines = {
    "-- The calibrated parameters of the Yang 2024 prototypes, written by",
    "-- examples/yang2024_calibration.lua from condition (a) only (the released",
    "-- data, examples/yang2024_measured.lua).  SI units.  Do not edit by hand:",
    "-- `make calibrate` makes it again.",
    "return {",
  }
  for _, name in ipairs { "eha", "cva" } do
    local f = fits[name]
    lines[#lines + 1] = string.format("  %s = {   -- %s, %s after %d evaluations, cost %.4g (start %.4g)", name,
                                      f.method, f.status, f.evaluations, f.cost, f.cost_start)
    for _, p in ipairs(f.parameters) do
      local sv = f.sensitivity[p.path]
      lines[#lines + 1] = string.format("    [%q] = %.9g,   -- sigma %.3g: %s", p.path, f.values[p.path], sv.sigma,
                                        sv.determined and "determined by (a)" or "poorly determined by (a)")
    end
    lines[#lines + 1] = "  },"
  end
  lines[#lines + 1] = "  -- condition (a) with these values, as the calibration computed it"
  lines[#lines + 1] = "  results = {"
  for _, name in ipairs { "eha", "cva" } do
    local keys = {}
    for k in pairs(after[name]) do keys[#keys + 1] = k end
    table.sort(keys)
    local parts = {}
    for _, k in ipairs(keys) do parts[#parts + 1] = string.format("%s = %.9g", k, after[name][k]) end
    lines[#lines + 1] = string.format("    %s = { %s },", name, table.concat(parts, ", "))
  end
  lines[#lines + 1] = "  },"
  lines[#lines + 1] = "}"
  return table.concat(lines, "\n") .. "\n"
end

local M = { eha_fit = eha_fit, cva_fit = cva_fit, eha_results = eha_results, cva_results = cva_results,
            eha_table = eha_table, cva_table = cva_table }
if ... == "yang2024_calibration" then return M end

-- ------------------------------------------------------------ fit (ehalab run ... fit)

if ... == "fit" then
  local fits, before, after = {}, {}, {}
  for _, item in ipairs { { "eha", eha_fit, eha_results, eha_table }, { "cva", cva_fit, cva_results, cva_table } } do
    local name, spec, results, tab = item[1], item[2], item[3], item[4]
    before[name] = results(spec.actuator)
    local f = eha.fit(spec)
    fits[name] = f
    after[name] = results(f.actuator)
    print(string.format("%s fit: %s after %d evaluations (%d improvements), cost %.4g -> %.4g",
      name:upper(), f.status, f.evaluations, f.iterations, f.cost_start, f.cost))
    print(f:report())
    print(tab(before[name], after[name]))
    print("")
  end
  local path = eha.write_text("yang2024_calibrated.lua", calibrated_module(fits, after))
  print("calibrated set written to " .. path)
  return
end

-- ------------------------------------------------------------ check (ehalab test / run)

-- Without "fit": the calibrated set the examples load, checked against the
-- results the calibration recorded (a change of the physics that moves them
-- asks for `make calibrate`), and the before/after tables of (a).
local test = require "ehalab.test"
test.procedure("Yang 2024: the calibrated set reproduces its condition (a)", function(t)
  local ok, cal = pcall(require, "yang2024_calibrated")
  t:truth("YC-FILE", "examples/yang2024_calibrated.lua loads", ok, not ok and tostring(cal) or nil)
  if not ok then return end
  for _, item in ipairs { { "eha", yeha, eha_results, eha_table }, { "cva", ycva, cva_results, cva_table } } do
    local name, mod, results, tab = item[1], item[2], item[3], item[4]
    local before, after = results(mod.uncalibrated), results(mod.actuator)
    local keys = {}
    for k in pairs(cal.results[name]) do keys[#keys + 1] = k end
    table.sort(keys)      -- the checks in a stable order
    for _, k in ipairs(keys) do
      local v = cal.results[name][k]
      -- 1e-3 relative on the means of 20 s of a run (the solver's
      -- tolerance); 3 % on a response time, which moves by up to 1.5 % when
      -- a parameter moves by 1e-9 (the rod breaks away from stiction near
      -- the 10 % crossing, so the solver's step sequence shows in it)
      local tol = k == "response_s" and 0.03 or 1e-3
      t:near("YC-" .. name:upper() .. "-" .. k, name .. " (a) " .. k .. " as calibrated", after[k], v,
             tol * math.abs(v) + 1e-9)
    end
    print(tab(before, after))
    print("")
  end
end)
