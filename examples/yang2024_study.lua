-- The blind predictions of Yang 2024: with the actuators calibrated on
-- condition (a) only (examples/yang2024_calibration.lua), predict the
-- load spectra (a)-(e) and the velocity steps (a)-(d) of both prototypes.
-- Conditions (b)-(e) were never seen by the calibration; the paper's
-- results for them are withheld and compared afterwards.
--
--   ehalab run examples/yang2024_study.lua --out DIR
--
-- prints the tables and writes DIR/results.json:
--   load_spectrum.{cva,eha}.{a..e}: input_W, output_W, efficiency_pct,
--     losses_W.{term}, tracking.{amplitude_error_mm, phase_error_rad}
--     (+ valve_inlet_W, efficiency_at_valve_inlet_pct for the CVA; follows)
--   velocity_step.{cva,eha}.{a..d}: response_time_ms, definition
--     (+ terminal_velocity_mm_s, power_end_W)
-- Under `ehalab test` its procedure checks what every prediction must
-- satisfy (the energy balance closes, the output is the work the motion did).
local eha = require "ehalab"
local test = require "ehalab.test"
local yeha = require "yang2024_eha"
local ycva = require "yang2024_cva"
local yt = require "yang2024_tests"

local models = {
  { name = "eha", mod = yeha, input = "P_electrical",
    terms = { "motor_copper", "motor_iron", "driver_switching", "driver_conduction", "pump_leakage",
              "pump_friction", "cylinder_leakage", "friction", "check_valves", "relief_valves" } },
  { name = "cva", mod = ycva, input = "P_supply",
    terms = { "pressure_line", "return_line", "valve_throttling", "valve_leakage", "cylinder_leakage", "friction" } },
}

-- a tracking amplitude error beyond this share of the command is "does not follow"
local FOLLOW_LIMIT = 0.2

local function load_spectrum(model, c)
  local r, msg, T = model.mod.spectrum(c)
  if not r then
    return eha.json_null, "the run failed: " .. tostring(msg)
  end
  local function m(name) return r:mean(name, T, 3 * T) end
  local out = { input_W = m(model.input), output_W = m("P_load"), losses_W = {} }
  out.efficiency_pct = 100 * out.output_W / out.input_W
  for _, term in ipairs(model.terms) do out.losses_W[term] = m("P_" .. term) end
  if model.name == "cva" then
    out.valve_inlet_W = out.input_W - out.losses_W.pressure_line
    out.efficiency_at_valve_inlet_pct = 100 * out.output_W / out.valve_inlet_W
  end
  local da, dphi = yt.tracking(r, c.f, T)
  out.tracking = { amplitude_error_mm = da * 1e3, phase_error_rad = dphi }
  out.follows = math.abs(da) <= FOLLOW_LIMIT * c.x0
  if not out.follows then
    out.note = string.format("does not follow: the amplitude is %.0f %% off the command (the paper notes the EHA " ..
                             "cannot follow condition (e))", 100 * da / c.x0)
  end
  out.energy_balance_relative = r.balance.relative
  return out, nil, r, T
end

local function velocity_step(model, s)
  local r, msg = model.mod.velocity_step(s)
  if not r then return eha.json_null, "the run failed: " .. tostring(msg) end
  local resp = yt.response_time(r)
  return {
    response_time_ms = resp and resp * 1e3 or eha.json_null,
    definition = yt.response_definition,
    terminal_velocity_mm_s = r:final("v") * 1e3,
    power_end_W = r:final(model.input),
    energy_balance_relative = r.balance.relative,
  }, nil, r
end

-- the whole study: results (for JSON) and the runs (for the checks)
local function study()
  local results = { load_spectrum = {}, velocity_step = {}, calibrated = yeha.calibrated and ycva.calibrated,
                    source = "ehalab predictions; calibrated on condition (a) only (examples/yang2024_calibration.lua)" }
  local runs = {}
  for _, model in ipairs(models) do
    local ls, vs = {}, {}
    for _, c in ipairs(yt.spectrum) do
      local out, why, r, T = load_spectrum(model, c)
      ls[c.id] = out
      if why then ls[c.id .. "_reason"] = why end
      runs[#runs + 1] = { model = model.name, id = c.id, r = r, T = T, c = c, out = out }
    end
    for _, s in ipairs(yt.steps) do
      local out, why = velocity_step(model, s)
      vs[s.id] = out
      if why then vs[s.id .. "_reason"] = why end
    end
    results.load_spectrum[model.name] = ls
    results.velocity_step[model.name] = vs
  end
  return results, runs
end

local function print_tables(res)
  for _, model in ipairs(models) do
    local rows = {}
    for _, c in ipairs(yt.spectrum) do
      local o = res.load_spectrum[model.name][c.id]
      if o == eha.json_null then
        rows[#rows + 1] = { c.id, "-", "-", "-", "-", "-", res.load_spectrum[model.name][c.id .. "_reason"] }
      else
        local l = o.losses_W
        local split = model.name == "eha"
          and string.format("motor %.1f, driver %.1f, pump %.1f, cylinder %.1f",
                l.motor_copper + l.motor_iron, l.driver_switching + l.driver_conduction,
                l.pump_leakage + l.pump_friction, l.cylinder_leakage + l.friction)
          or string.format("lines %.1f, throttling %.1f, valve leak %.1f, cylinder %.1f",
                l.pressure_line + l.return_line, l.valve_throttling, l.valve_leakage, l.cylinder_leakage + l.friction)
        rows[#rows + 1] = { c.id, string.format("%.1f W", o.input_W), string.format("%.1f W", o.output_W),
          string.format("%.1f %%", o.efficiency_pct), string.format("%.3f mm", o.tracking.amplitude_error_mm),
          string.format("%.3f rad", o.tracking.phase_error_rad), split .. (o.note and ("; " .. o.note) or "") }
      end
    end
    print(string.format("%s load spectra (Table 3, loads x 10), means over two periods after the first:", model.name:upper()))
    print(eha.text_table { header = { "test", "input", "output", "efficiency", "amplitude error", "phase error",
                                     "losses (W)" }, rows = rows })
    print("")
    rows = {}
    for _, s in ipairs(yt.steps) do
      local o = res.velocity_step[model.name][s.id]
      rows[#rows + 1] = { s.id, string.format("%.0f -> %.0f mm/s, %.0f kN", s.v0 * 1e3, s.v1 * 1e3, s.F / 1e3),
        o == eha.json_null and "-" or (o.response_time_ms == eha.json_null and "never" or string.format("%.1f ms", o.response_time_ms)),
        o == eha.json_null and "-" or string.format("%.2f mm/s", o.terminal_velocity_mm_s) }
    end
    print(string.format("%s velocity steps (Table 4), response time = %s:", model.name:upper(), yt.response_definition))
    print(eha.text_table { header = { "step", "condition", "response", "terminal velocity" }, rows = rows })
    print("")
  end
end

local M = { study = study, print_tables = print_tables }
if ... == "yang2024_study" then return M end

test.procedure("Yang 2024: blind predictions of (a)-(e) with the actuators calibrated on (a)", function(t)
  t:truth("YS-CAL", "both actuators carry the calibrated set (examples/yang2024_calibrated.lua)",
          yeha.calibrated and ycva.calibrated)
  local res, runs = study()
  for _, run in ipairs(runs) do
    local tag = run.model:upper() .. "-" .. run.id
    t:truth("YS-RUN-" .. tag, "load spectrum " .. tag .. " ran", run.r ~= nil,
            run.r == nil and res.load_spectrum[run.model][run.id .. "_reason"] or nil)
    if run.r then
      t:max("YS-BAL-" .. tag, "energy balance residual, " .. tag, math.abs(run.r.balance.relative), 1e-4)
      -- the work of the motion made: F0 a_v sin(phi_v)/2 with v's fundamental
      local a_v, phi = run.r:harmonic("v", run.c.f, run.T)
      local P_expect = 0.5 * run.c.F0 * a_v * math.sin(phi)
      t:near("YS-POUT-" .. tag, "output = F0 a_v sin(phi_v)/2 of the motion made, " .. tag .. " (W)",
             run.out.output_W, P_expect, 0.01 * P_expect)
    end
  end
  print_tables(res)
  local path = eha.write_json("results.json", res)
  t:truth("YS-JSON", "results.json written (" .. tostring(path) .. ")", path ~= nil)
end)

return M
