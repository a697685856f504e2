-- The whole third paper, Yang et al. 2024 (CVA vs EHA), as blind predictions:
-- with the two prototypes calibrated on condition (a) only
-- (examples/yang2024_calibration.lua), predict the load spectra (a)-(e)
-- (Table 3) and the velocity steps (a)-(d) (Table 4), the load-holding loss
-- (Fig 25), the flight mission (Table 20) and the sensitivity of the losses
-- to the power-flow parameters over the ten oil temperatures (Tables 21-22).
-- Conditions (b)-(e) were never seen by the calibration; the paper's results
-- for them are withheld and compared afterwards.
--
--   ehalab run examples/yang2024_study.lua --out DIR [quick]   (quick: fewer samples; ehalab test FILE -- quick)
--
-- prints every table and writes DIR/results.json:
--   load_spectrum_rig.{cva,eha}.{a..e}: the same tests on Yang's loading rig:
--     input_W, output_W, efficiency_pct, force_error_max_N, force_error_pct
--   load_spectrum.{cva,eha}.{a..e}: input_W, output_W, efficiency_pct,
--     efficiency_with_source_pct, losses_W.{term}, stages_W.{stage},
--     tracking.{amplitude_error_mm, phase_error_rad}
--     (+ valve_inlet_W, efficiency_at_valve_inlet_pct for the CVA)
--   velocity_step.{cva,eha}.{a..d}: response_time_ms, definition,
--     terminal_velocity_mm_s, power_end_W
--   holding.{cva,eha}: [{ force_kN, loss_W, loss_with_source_W, closed_form_W, equilibrium_W }]
--   mission.{cva,eha}: { efficiency_pct, efficiency_with_source_pct, loss_W, losses_W, segments }
--   sensitivity.{cva,eha}.{PARAM}: { mean, std } of the total power loss,
--     and outputs.{output}.{mean, std} of each of Yang's four outputs
-- and the report DIR/yang2024_study.md with a CSV per table and the figures
-- (PNG and SVG) a reader of the paper compares: tracking and force per load
-- spectrum (Figs 9-12), loss shares (Figs 23-24), holding loss against force
-- (Fig 25), sensitivity bars (Figs 28-29).
-- Under `ehalab test` its procedure checks what every prediction must
-- satisfy (the energy balance closes, the output is the work the motion did,
-- the holding simulation reaches the equilibrium's loss).
local eha = require "ehalab"
local test = require "ehalab.test"
local yeha = require "yang2024_eha"
local ycva = require "yang2024_cva"
local yt = require "yang2024_tests"

-- "quick" (make check): fewer samples, temperatures and forces; the same tables
local quick = false
for _, a in ipairs { ... } do if a == "quick" then quick = true end end

local RES = quick and { samples = 500, sens_samples = 3, temperatures = { -20, 40, 100 }, forces = { 0, 50, 100 } }
                   or { samples = 2000, sens_samples = 9,
                        -- Yang Table 22: the ten oil temperatures (degC)
                        temperatures = { -55, -40, -20, 0, 20, 40, 60, 80, 100, 135 },
                        forces = { 0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100 } }   -- kN, Fig 25's range (loads x 10)

local models = {
  -- Yang section 5.2 (1): the EHA's generator, distribution and transformer 90 %
  { name = "eha", mod = yeha, input = "electrical", source = { generation = 0.9, distribution = 1, name = "generator and distribution" },
    terms = { "motor_copper", "motor_iron", "driver_switching", "driver_conduction", "pump_leakage",
              "pump_friction", "cylinder_leakage", "friction", "check_valves", "relief_valves" } },
  -- Yang section 5.2 (1): the CVA's gearbox-driven EDP 85 % (mechanical 90 %, volumetric 95 %)
  { name = "cva", mod = ycva, input = "supply", source = { efficiency = 0.85, name = "engine-driven pump" },
    terms = { "pressure_line", "return_line", "valve_throttling", "valve_leakage", "cylinder_leakage", "friction" } },
}
local function eta_source(model) return model.source.efficiency or model.source.generation * model.source.distribution end

-- a tracking amplitude error beyond this share of the command is "does not follow"
local FOLLOW_LIMIT = 0.2

local function conditions()
  local c = {}
  for _, s in ipairs(yt.spectrum) do c[#c + 1] = { id = s.id, amplitude = s.x0, frequency = s.f, load = s.F0 } end
  return c
end

-- Table 3 on both prototypes: one act:load_spectrum call each (the five on threads)
local function load_spectra(model)
  local ls = model.mod.actuator:load_spectrum { conditions = conditions(), samples = RES.samples, source = model.source }
  local out = {}
  for i, s in ipairs(ls) do
    local c = yt.spectrum[i]
    if s.error then
      out[c.id] = eha.json_null
      out[c.id .. "_reason"] = "the run failed: " .. s.error
    else
      -- the input is the source's delivery: the drive's electrical power, the supply's p q
      local input = s.terms[model.input]
      local o = { input_W = input, output_W = s.output, losses_W = {}, stages_W = s.stages,
                  efficiency_pct = 100 * s.output / input,
                  efficiency_with_source_pct = 100 * s.output / (input / eta_source(model)) }
      for _, term in ipairs(model.terms) do o.losses_W[term] = s.losses[term] end
      if model.name == "cva" then
        o.valve_inlet_W = input - s.losses.pressure_line
        o.efficiency_at_valve_inlet_pct = 100 * s.output / o.valve_inlet_W
      end
      local da = s.tracking.amplitude_error
      o.tracking = { amplitude_error_mm = da * 1e3, phase_error_rad = s.tracking.phase_error }
      o.follows = math.abs(da) <= FOLLOW_LIMIT * c.x0
      if not o.follows then
        o.note = string.format("does not follow: the amplitude is %.0f %% off the command (the paper notes the EHA " ..
                               "cannot follow condition (e))", 100 * da / c.x0)
      end
      o.energy_balance_relative = s.balance_relative
      out[c.id] = o
    end
  end
  return out, ls
end

-- Table 3 on Yang's rig (yang2024_tests.rig: a loading cylinder under PID +
-- feedforward with Table 5's gains) instead of the prescribed force: what
-- the prototypes met.  Ten runs, each its own actuator: on all cores through
-- eha.sweep.
local function rig_spectra()
  local runs = {}
  for _, model in ipairs(models) do
    for _, c in ipairs(yt.spectrum) do runs[#runs + 1] = { model = model, c = c } end
  end
  local index = {}
  for k = 1, #runs do index[k] = k end
  local sw = eha.sweep { parameters = { { name = "run", values = index } }, design = "list", progress = false,
    evaluate = function(v)
      local run = runs[v.run]
      local spec = run.model.mod.actuator:spec()
      spec.rig = yt.rig(run.c.id)
      local s = eha.actuator(spec):load_spectrum { amplitude = run.c.x0, frequency = run.c.f, load = run.c.F0,
                                                   samples = RES.samples, workers = 1 }
      if s.error then error(s.error, 0) end
      local r, T = s.result, 1 / run.c.f
      return { input = s.terms[run.model.input], output = s.output, balance = s.balance_relative,
               force_error = math.max(r:max("F_rig_error", T, 3 * T), -r:min("F_rig_error", T, 3 * T)) }
    end }
  local out = {}
  for k, run in ipairs(runs) do
    local name, id = run.model.name, run.c.id
    out[name] = out[name] or {}
    local o = sw.runs[k]
    if o.error then
      out[name][id], out[name][id .. "_reason"] = eha.json_null, o.error
    else
      local x = o.outputs
      out[name][id] = { input_W = x.input, output_W = x.output, efficiency_pct = 100 * x.output / x.input,
                        force_error_max_N = x.force_error, force_error_pct = 100 * x.force_error / run.c.F0,
                        energy_balance_relative = x.balance }
    end
  end
  return out
end

-- Table 4: open-loop steps of the drive's ideal command (D w = A v; the valve's orifice law)
local function velocity_steps(model)
  local steps = {}
  for _, s in ipairs(yt.steps) do steps[#steps + 1] = { id = s.id, from = s.v0, to = s.v1, load = s.F } end
  local vs = model.mod.actuator:velocity_step { steps = steps, at = yt.step_at,
                                                duration = model.name == "eha" and "1.5 s" or "0.4 s" }
  local out = {}
  for i, s in ipairs(vs) do
    local id = yt.steps[i].id
    if s.error then
      out[id] = eha.json_null
      out[id .. "_reason"] = "the run failed: " .. s.error
    else
      out[id] = { response_time_ms = s.response_time and s.response_time * 1e3 or eha.json_null,
                  definition = s.definition, terminal_velocity_mm_s = s.terminal * 1e3, power_end_W = s.power_end,
                  energy_balance_relative = s.balance_relative }
    end
  end
  return out, vs
end

-- Fig 25: the loss holding a force at mid-stroke.  The CVA with its EDP
-- (supply.compensated: the pump leaks at the supply pressure whatever the
-- flow) for the loss with the source; the EHA's electrical input over 90 %.
local HOLD = "3 s"
local function holding(model)
  local forces = {}
  for _, f in ipairs(RES.forces) do forces[#forces + 1] = f * 1e3 end
  -- a 3 s hold: the CVA's PI and its stuck rod need it to feed the leakage steadily (at 1.5 s the spool
  -- still moves the 10 kN case by 40 % off its equilibrium's loss)
  local h = model.mod.actuator:holding { forces = forces, hold = HOLD }
  local hs = model.name == "cva" and model.mod.with_edp:holding { forces = forces, hold = HOLD } or nil
  local out = {}
  for i, x in ipairs(h) do
    local row = { force_kN = x.force / 1e3 }
    if x.error then
      row.loss_W, row.reason = eha.json_null, x.error
    else
      row.loss_W = x.loss
      row.loss_with_source_W = hs and not hs[i].error and hs[i].input or x.input / eta_source(model)
    end
    -- Yang's eq 36 counts the EDP's volumetric loss: the CVA's closed form is the one with its EDP
    local y = (hs and hs[i] or x).yang
    row.closed_form_W = y and y.loss or eha.json_null
    row.closed_form_terms = y and y.terms or eha.json_null
    row.equilibrium_W = x.equilibrium and x.equilibrium.loss or eha.json_null
    out[i] = row
  end
  return out, h, hs
end

-- Table 20: the flap actuator's mission.  The paper gives the levels only
-- as words; chosen here from Table 3's own range (loads x 10): a medium load
-- of 20 kN (tests (c), (d)), a high one of 50 kN (test (a)); a low speed of
-- 2.5 mm at 0.2 Hz (3.1 mm/s peak: trimming), a medium one of 5 mm at
-- 0.5 Hz (15.7 mm/s, test (c)) and a high one of 25 mm at 0.2 Hz (31.4 mm/s,
-- test (b)).  The landing run (F8) holds the flap under the medium load.
local MISSION = {
  segments = {
    { id = "F1", name = "takeoff run", share = "1.9 %", load = "medium", speed = "low" },
    { id = "F2", name = "climb", share = "3.5 %", load = "medium", speed = "medium" },
    { id = "F3", name = "cruise", share = "22.1 %", load = "medium", speed = "low" },
    { id = "F4", name = "circling", share = "22.2 %", load = "high", speed = "high" },
    { id = "F5", name = "mission", share = "9.6 %", load = "high", speed = "high" },
    { id = "F6", name = "cruise", share = "22.5 %", load = "medium", speed = "low" },
    { id = "F7", name = "landing", share = "7.1 %", load = "medium", speed = "medium" },
    { id = "F8", name = "landing run", share = "11.1 %", load = "medium", speed = "hold" },
  },
  levels = {
    load = { medium = "20 kN", high = "50 kN" },
    speed = { low = { amplitude = "2.5 mm", frequency = "0.2 Hz" }, medium = { amplitude = "5 mm", frequency = "0.5 Hz" },
              high = { amplitude = "25 mm", frequency = "0.2 Hz" }, hold = "hold" },
  },
}

local function mission(model)
  local m = eha.mission(model.mod.actuator, { segments = MISSION.segments, levels = MISSION.levels, source = model.source,
                                              samples = RES.samples })
  local segs = {}
  for i, s in ipairs(m.segments) do
    segs[i] = { id = s.id, name = s.name, share = s.share, input_W = s.input or eha.json_null,
                output_W = s.output or eha.json_null, loss_W = s.loss or eha.json_null, reason = s.error }
  end
  return { efficiency_pct = 100 * m.efficiency, efficiency_with_source_pct = 100 * m.efficiency_with_source,
           input_W = m.input, output_W = m.output, loss_W = m.loss, losses_W = m.losses, loss_shares = m.shares,
           segments = segs, reason = m.error }, m
end

-- Tables 21-22: the sensitivity of Yang's four outputs to the power-flow
-- parameters over the oil temperatures, each operating point (q_t or n_p
-- against dp) a steady open-loop run of the actuator.  Table 21 prints the
-- line lengths l_p1, l_p2 in mm, [5, 15]: the rig's lines are 10 m
-- (yang2024_cva.lua), so read m (doc/papers.md).
local LPM = 1e-3 / 60
local SENS = {
  cva = {
    parameters = { d_p1 = { "5 mm", "15 mm" }, l_p1 = { "5 m", "15 m" }, d_p2 = { "10 mm", "20 mm" }, l_p2 = { "5 m", "15 m" },
                   q_t = { 0, 12 * LPM }, p_s = { "14 MPa", "28 MPa" }, dp = { "5 MPa", "20 MPa" } },
    outputs = { "pipeline_loss", "throttling_loss", "total_loss", "efficiency" },
  },
  eha = {
    parameters = { n_p = { 0, "6000 rpm" }, dp = { "5 MPa", "20 MPa" }, D_p = { "1 cm3/rev", "3 cm3/rev" } },
    outputs = { "pump_loss", "motor_loss", "total_loss", "efficiency" },
  },
}
local SETTLE, SPAN = 0.07, 0.03   -- s: a steady run, and the span of its means

local function steady_means(r, names)
  local t1 = r:final("t")
  local m = {}
  for _, n in ipairs(names) do m[n] = r:mean("P_" .. n, t1 - SPAN, t1) end
  return m
end

local function losses_of(r)
  local t1 = r:final("t")
  local total = 0
  for _, l in ipairs(r.ledger) do
    if l.kind == "loss" then total = total + r:mean("P_" .. l.name, t1 - SPAN, t1) end
  end
  return total
end

local evaluate = {
  cva = function(x, T)
    -- the adaptors scale with their pipe: the rig's are 0.6 of it on both lines (Table 1: 6/10 and 9.6/16 mm)
    local a = ycva.actuator:with { ["pressure_line.diameter"] = x.d_p1, ["pressure_line.length"] = x.l_p1,
                                   ["pressure_line.adaptor_diameter"] = 0.6 * x.d_p1,
                                   ["return_line.diameter"] = x.d_p2, ["return_line.length"] = x.l_p2,
                                   ["return_line.adaptor_diameter"] = 0.6 * x.d_p2,
                                   ["supply.pressure"] = x.p_s, ["fluid.temperature"] = T + 273.15 }
    local A = ycva.area
    local F, v = x.dp * A, x.q_t / A
    -- the ideal opening ignores the lines' drop: correct it twice by the flow it gave (flow ~ opening)
    local cmd, r = a:velocity_command(v, F)
    for pass = 1, 3 do
      r = assert(a:run { mode = "open", command = cmd, load = F, duration = SETTLE + SPAN, dt = "0.5 ms" })
      local t1 = r:final("t")
      local v_got = r:mean("v", t1 - SPAN, t1)
      if v == 0 or pass == 3 or v_got <= 0 then break end
      cmd = cmd * v / v_got
    end
    local m = steady_means(r, { "pressure_line", "return_line", "valve_throttling", "supply", "load" })
    return { pipeline_loss = m.pressure_line + m.return_line, throttling_loss = m.valve_throttling,
             total_loss = losses_of(r), efficiency = m.load / m.supply }
  end,
  eha = function(x, T)
    -- a gear pump's displacement is 2 pi B (R_a^2 - R^2): the same gears, a wider pump (Table 2: 7 mm for 2.1 mL/rev)
    -- Yang's power-flow model has no drive limits, and at -55 degC (1.36 Pa s) the gear pump's viscous
    -- torque alone exceeds what the drive's current and bus voltage give at 6000 rpm: both limits are
    -- lifted so that every operating point of Table 21 is one (neither enters a loss formula: the
    -- losses are still the model's at that current and speed)
    local a = yeha.actuator:with { ["pump.displacement"] = x.D_p, ["pump.width"] = 7e-3 * x.D_p / yeha.displacement,
                                   ["fluid.temperature"] = T + 273.15, ["motor.i_max"] = 1000,
                                   ["motor.bus_voltage"] = 1e4 }
    local F = x.dp * yeha.area
    local r = assert(a:run { mode = "open", command = x.n_p, load = F, duration = SETTLE + SPAN, dt = "0.5 ms" })
    local m = steady_means(r, { "pump_leakage", "pump_friction", "motor_copper", "motor_iron", "electrical", "load" })
    return { pump_loss = m.pump_leakage + m.pump_friction, motor_loss = m.motor_copper + m.motor_iron,
             total_loss = losses_of(r), efficiency = m.load / m.electrical }
  end,
}

local function sensitivity(model)
  local spec = SENS[model.name]
  -- every point a steady run: on all cores (eha.sensitivity's workers are eha.sweep's)
  local s = eha.sensitivity { parameters = spec.parameters, samples = RES.sens_samples, conditions = RES.temperatures,
                              evaluate = evaluate[model.name], workers = 0 }
  local out = {}
  for p in pairs(spec.parameters) do
    out[p] = { mean = s.total_loss[p].mean, std = s.total_loss[p].std, outputs = {} }
    for _, o in ipairs(spec.outputs) do out[p].outputs[o] = { mean = s[o][p].mean, std = s[o][p].std } end
  end
  return out, s
end

-- the whole study: results (for JSON) and what the checks and the report need
local function study()
  local results = { load_spectrum = {}, velocity_step = {}, holding = {}, mission = {}, sensitivity = {},
                    calibrated = yeha.calibrated and ycva.calibrated, quick = quick,
                    source = "ehalab predictions; calibrated on condition (a) only (examples/yang2024_calibration.lua)" }
  local raw = {}
  -- the sensitivity first: its points run in forked workers, which are cheapest to fork while the
  -- heap is small (the other studies keep their runs' samples for the report)
  for _, model in ipairs(models) do
    raw[model.name] = {}
    results.sensitivity[model.name], raw[model.name].sens = sensitivity(model)
  end
  results.load_spectrum_rig = rig_spectra()
  for _, model in ipairs(models) do
    local r = raw[model.name]
    results.load_spectrum[model.name], r.ls = load_spectra(model)
    results.velocity_step[model.name], r.vs = velocity_steps(model)
    results.holding[model.name], r.hold, r.hold_source = holding(model)
    results.mission[model.name], r.mission = mission(model)
  end
  return results, raw
end

local function f1(v, unit) return v == eha.json_null and "-" or string.format("%.1f%s", v, unit or "") end

local function print_tables(res)
  for _, model in ipairs(models) do
    local rows = {}
    for _, c in ipairs(yt.spectrum) do
      local o = res.load_spectrum[model.name][c.id]
      if o == eha.json_null then
        rows[#rows + 1] = { c.id, "-", "-", "-", "-", "-", "-", res.load_spectrum[model.name][c.id .. "_reason"] }
      else
        local l = o.losses_W
        local split = model.name == "eha"
          and string.format("motor %.1f, driver %.1f, pump %.1f, cylinder %.1f",
                l.motor_copper + l.motor_iron, l.driver_switching + l.driver_conduction,
                l.pump_leakage + l.pump_friction, l.cylinder_leakage + l.friction)
          or string.format("lines %.1f, throttling %.1f, valve leak %.1f, cylinder %.1f",
                l.pressure_line + l.return_line, l.valve_throttling, l.valve_leakage, l.cylinder_leakage + l.friction)
        rows[#rows + 1] = { c.id, string.format("%.1f W", o.input_W), string.format("%.1f W", o.output_W),
          string.format("%.1f %%", o.efficiency_pct), string.format("%.1f %%", o.efficiency_with_source_pct),
          string.format("%.3f mm", o.tracking.amplitude_error_mm),
          string.format("%.3f rad", o.tracking.phase_error_rad), split .. (o.note and ("; " .. o.note) or "") }
      end
    end
    print(string.format("%s load spectra (Table 3, loads x 10), means over two periods after the first; source %s %.0f %%:",
                        model.name:upper(), model.source.name, 100 * eta_source(model)))
    print(eha.text_table { header = { "test", "input", "output", "efficiency", "with source", "amplitude error",
                                     "phase error", "losses (W)" }, rows = rows })
    print("")
    rows = {}
    for _, c in ipairs(yt.spectrum) do
      local o, ideal = res.load_spectrum_rig[model.name][c.id], res.load_spectrum[model.name][c.id]
      rows[#rows + 1] = o == eha.json_null and { c.id, "-", "-", "-", "-", res.load_spectrum_rig[model.name][c.id .. "_reason"] }
        or { c.id, string.format("%.1f W", o.input_W), string.format("%.1f W", o.output_W),
             string.format("%.1f %%", o.efficiency_pct), string.format("%.0f N (%.2f %%)", o.force_error_max_N, o.force_error_pct),
             ideal ~= eha.json_null and string.format("%+.1f W", o.output_W - ideal.output_W) or "-" }
    end
    print(string.format("%s load spectra on Yang's rig (Tables 5 and 12: PID + feedforward on the loading cylinder):",
                        model.name:upper()))
    print(eha.text_table { header = { "test", "input", "output", "efficiency", "largest force error",
                                     "output against the prescribed force" }, rows = rows })
    print("")
    rows = {}
    local definition
    for _, s in ipairs(yt.steps) do
      local o = res.velocity_step[model.name][s.id]
      if o ~= eha.json_null then definition = o.definition end
      rows[#rows + 1] = { s.id, string.format("%.0f -> %.0f mm/s, %.0f kN", s.v0 * 1e3, s.v1 * 1e3, s.F / 1e3),
        o == eha.json_null and "-" or (o.response_time_ms == eha.json_null and "never" or string.format("%.1f ms", o.response_time_ms)),
        o == eha.json_null and "-" or string.format("%.2f mm/s", o.terminal_velocity_mm_s),
        o == eha.json_null and "-" or string.format("%.0f W", o.power_end_W) }
    end
    print(string.format("%s velocity steps (Table 4), response time = %s:", model.name:upper(), tostring(definition)))
    print(eha.text_table { header = { "step", "condition", "response", "terminal velocity", "power at the end" }, rows = rows })
    print("")
    rows = {}
    for _, h in ipairs(res.holding[model.name]) do
      rows[#rows + 1] = { string.format("%.0f kN", h.force_kN), f1(h.loss_W, " W"), f1(h.loss_with_source_W or eha.json_null, " W"),
                          f1(h.closed_form_W, " W"), f1(h.equilibrium_W, " W") }
    end
    print(string.format("%s load holding (Fig 25) at mid-stroke, means over the last 0.5 s of a 0.5 s ramp and a %s hold:",
                        model.name:upper(), HOLD))
    print(eha.text_table { header = { "force", "loss (simulated)", "with source", "Yang eqs 36-37", "equilibrium" }, rows = rows })
    print("")
    local m = res.mission[model.name]
    rows = {}
    for _, s in ipairs(m.segments) do
      rows[#rows + 1] = { s.id, s.name, string.format("%.1f %%", 100 * s.share), f1(s.input_W, " W"), f1(s.output_W, " W"),
                          f1(s.loss_W, " W") }
    end
    print(string.format("%s mission (Table 20): efficiency %.2f %%, %.2f %% with the source; mean loss %.1f W",
                        model.name:upper(), m.efficiency_pct, m.efficiency_with_source_pct, m.loss_W))
    print(eha.text_table { header = { "phase", "profile", "time", "input", "output", "loss" }, rows = rows })
    print("")
    rows = {}
    local names = {}
    for p in pairs(res.sensitivity[model.name]) do names[#names + 1] = p end
    table.sort(names)
    for _, p in ipairs(names) do
      local s = res.sensitivity[model.name][p]
      local row = { p }
      for _, o in ipairs(SENS[model.name].outputs) do
        row[#row + 1] = string.format("%+.3f (%.3f)", s.outputs[o].mean, s.outputs[o].std)
      end
      rows[#rows + 1] = row
    end
    local header = { "parameter" }
    for _, o in ipairs(SENS[model.name].outputs) do header[#header + 1] = o .. " mean (std)" end
    print(string.format("%s sensitivity (Tables 21-22), %d samples, %d oil temperatures:", model.name:upper(),
                        RES.sens_samples, #RES.temperatures))
    print(eha.text_table { header = header, rows = rows })
    print("")
  end
end

-- ------------------------------------------------------------ the report

-- the loss groups of Figs 23-24 and 26-27, by ledger term
local GROUPS = {
  eha = { { "motor", { "motor_copper", "motor_iron" } }, { "driver", { "driver_switching", "driver_conduction" } },
          { "pump", { "pump_leakage", "pump_friction" } }, { "cylinder", { "cylinder_leakage", "friction" } },
          { "valves", { "check_valves", "relief_valves" } } },
  cva = { { "lines", { "pressure_line", "return_line" } }, { "throttling", { "valve_throttling" } },
          { "valve leakage", { "valve_leakage" } }, { "cylinder", { "cylinder_leakage", "friction" } } },
}
local function group_sum(losses, terms)
  local sum = 0
  for _, term in ipairs(terms) do sum = sum + (losses[term] or 0) end
  return sum
end

local function write_report(res, raw)
  local report = require "ehalab.report"
  local rep = report.new { name = "yang2024_study", title = "Yang 2024, CVA against EHA: the blind predictions" }
  rep:paragraph("Both prototypes calibrated on load spectrum (a) only (examples/yang2024_calibration.lua); " ..
                "(b)-(e), the velocity steps, holding, the mission and the sensitivity are predictions" ..
                (quick and " (quick: reduced resolution)" or "") .. ".")
  local tests = {}
  for _, c in ipairs(yt.spectrum) do tests[#tests + 1] = "(" .. c.id .. ")" end
  for _, model in ipairs(models) do
    local N = model.name:upper()
    local ls, r = res.load_spectrum[model.name], raw[model.name]
    rep:heading(N .. ": load spectra (Table 3, loads x 10)")
    local rows = {}
    for _, c in ipairs(yt.spectrum) do
      local o = ls[c.id]
      if o == eha.json_null then
        rows[#rows + 1] = { c.id, ls[c.id .. "_reason"] }
      else
        rows[#rows + 1] = { c.id, o.input_W, o.output_W, o.efficiency_pct, o.efficiency_with_source_pct,
                            o.tracking.amplitude_error_mm, o.tracking.phase_error_rad, o.note or "" }
      end
    end
    local rig_rows = {}
    for _, c in ipairs(yt.spectrum) do
      local o = res.load_spectrum_rig[model.name][c.id]
      rig_rows[#rig_rows + 1] = o == eha.json_null and { c.id, res.load_spectrum_rig[model.name][c.id .. "_reason"] }
        or { c.id, o.input_W, o.output_W, o.efficiency_pct, o.force_error_max_N, o.force_error_pct }
    end
    rep:table { id = model.name .. "-load-spectra-rig", caption = N .. " load spectra on Yang's rig (PID + feedforward, Table 5)",
                header = { "test", "input", "output", "efficiency", "largest force error", "of F0" },
                units = { nil, "W", "W", "%", "N", "%" }, format = { nil, "%.1f", "%.1f", "%.1f", "%.0f", "%.2f" },
                rows = rig_rows }
    rep:table { id = model.name .. "-load-spectra", caption = N .. " load spectra, means over two periods after the first",
                header = { "test", "input", "output", "efficiency", "with source", "amplitude error", "phase error", "note" },
                units = { nil, "W", "W", "%", "%", "mm", "rad" }, format = { nil, "%.1f", "%.1f", "%.1f", "%.1f", "%.3f", "%.3f" },
                rows = rows }
    -- Figs 9-12: the rod against the command, and the load, over the whole run
    for i, s in ipairs(r.ls) do
      if s.result and not s.error then
        local d = report.series(s.result, { "t", "x_ref", "x", "F_external" }, { 1, 1e3, 1e3, 1e-3 })
        rep:figure { id = model.name .. "-tracking-" .. yt.spectrum[i].id,
                     caption = string.format("%s load spectrum (%s): position and load force", N, yt.spectrum[i].id),
                     plot = { xlabel = "t [s]", panels = {
                       { ylabel = "x [mm]", series = { { label = "command", x = d[1], y = d[2] }, { label = "rod", x = d[1], y = d[3] } } },
                       { ylabel = "F [kN]", series = { { label = "load", x = d[1], y = d[4] } } } } } }
      end
    end
    -- Figs 23-24: the loss shares per test
    local series = {}
    for _, g in ipairs(GROUPS[model.name]) do
      local y = {}
      for k, c in ipairs(yt.spectrum) do
        local o = ls[c.id]
        local total = 0
        if o ~= eha.json_null then for _, w in pairs(o.losses_W) do total = total + w end end
        y[k] = o ~= eha.json_null and 100 * group_sum(o.losses_W, g[2]) / total or 0 / 0
      end
      series[#series + 1] = { label = g[1], y = y, style = "bars" }
    end
    rep:figure { id = model.name .. "-loss-shares", caption = N .. " loss shares per load spectrum (Figs 23-24)",
                 plot = { panels = { { ylabel = "share of the losses [%]", categories = tests, stacked = true, series = series } } } }

    rep:heading(N .. ": velocity steps (Table 4)")
    rows = {}
    for _, st in ipairs(yt.steps) do
      local o = res.velocity_step[model.name][st.id]
      rows[#rows + 1] = o == eha.json_null and { st.id, res.velocity_step[model.name][st.id .. "_reason"] }
        or { st.id, st.v0 * 1e3, st.v1 * 1e3, st.F / 1e3,
             o.response_time_ms == eha.json_null and "never" or o.response_time_ms, o.terminal_velocity_mm_s, o.power_end_W }
    end
    rep:table { id = model.name .. "-velocity-steps", caption = N .. " open-loop velocity steps; response time = " ..
                (r.vs[1] and r.vs[1].definition or ""),
                header = { "step", "from", "to", "load", "response time", "terminal velocity", "power at the end" },
                units = { nil, "mm/s", "mm/s", "kN", "ms", "mm/s", "W" }, format = { nil, "%.0f", "%.0f", "%.0f", "%.1f", "%.2f", "%.0f" },
                rows = rows }

    rep:heading(N .. ": mission (Table 20)")
    local m = res.mission[model.name]
    rows = {}
    for _, sg in ipairs(m.segments) do rows[#rows + 1] = { sg.id, sg.name, 100 * sg.share, sg.input_W, sg.output_W, sg.loss_W } end
    rep:paragraph(string.format("Efficiency over the mission %.2f %%, %.2f %% with the source (%s, %.0f %%).",
                                m.efficiency_pct, m.efficiency_with_source_pct, model.source.name, 100 * eta_source(model)))
    rep:table { id = model.name .. "-mission", caption = N .. " mission phases",
                header = { "phase", "profile", "time", "input", "output", "loss" }, units = { nil, nil, "%", "W", "W", "W" },
                format = { nil, nil, "%.1f", "%.1f", "%.1f", "%.1f" }, rows = rows }
    local names, shares = {}, {}
    for _, g in ipairs(GROUPS[model.name]) do
      names[#names + 1] = g[1]
      shares[#shares + 1] = 100 * group_sum(m.losses_W, g[2]) / m.loss_W
    end
    rep:figure { id = model.name .. "-mission-losses", caption = N .. " loss shares over the mission (Figs 26-27)",
                 plot = { panels = { { ylabel = "share of the losses [%]", categories = names,
                                       series = { { label = N, y = shares, style = "bars" } } } } } }

    rep:heading(N .. ": sensitivity (Tables 21-22)")
    local params = {}
    for p in pairs(res.sensitivity[model.name]) do params[#params + 1] = p end
    table.sort(params)
    rows = {}
    for _, p in ipairs(params) do
      local row = { p }
      for _, o in ipairs(SENS[model.name].outputs) do
        local e = res.sensitivity[model.name][p].outputs[o]
        row[#row + 1] = e.mean
        row[#row + 1] = e.std
      end
      rows[#rows + 1] = row
    end
    local header = { "parameter" }
    for _, o in ipairs(SENS[model.name].outputs) do header[#header + 1] = o .. " mean"; header[#header + 1] = o .. " std" end
    rep:table { id = model.name .. "-sensitivity", caption = string.format("%s sensitivity index, %d samples, %d oil temperatures",
                N, RES.sens_samples, #RES.temperatures), header = header, format = "%.3f", rows = rows }
    local panels = {}
    for _, o in ipairs(SENS[model.name].outputs) do
      local mean, std = {}, {}
      for k, p in ipairs(params) do
        mean[k] = res.sensitivity[model.name][p].outputs[o].mean
        std[k] = res.sensitivity[model.name][p].outputs[o].std
      end
      panels[#panels + 1] = { ylabel = o, categories = params,
                              series = { { label = "mean", y = mean, style = "bars" }, { label = "std", y = std, style = "bars" } } }
    end
    rep:figure { id = model.name .. "-sensitivity", caption = N .. " sensitivity over the oil temperatures (Figs 28-29)",
                 plot = { panels = panels } }
  end

  -- Fig 25: both actuators holding
  rep:heading("Load holding (Fig 25)")
  local rows, series = {}, {}
  for _, model in ipairs(models) do
    local fx, with, sim, closed = {}, {}, {}, {}
    for i, h in ipairs(res.holding[model.name]) do
      rows[#rows + 1] = { model.name:upper(), h.force_kN, h.loss_W, h.loss_with_source_W, h.closed_form_W, h.equilibrium_W }
      fx[i], with[i], sim[i] = h.force_kN, h.loss_with_source_W or 0 / 0, h.loss_W == eha.json_null and 0 / 0 or h.loss_W
      closed[i] = h.closed_form_W == eha.json_null and 0 / 0 or h.closed_form_W
    end
    -- as Yang compares them: the CVA with its engine-driven pump (eq 36), the EHA from its drive on (eq 37)
    series[#series + 1] = model.name == "cva"
      and { label = "CVA with its EDP (simulated)", x = fx, y = with, style = "points" }
      or { label = "EHA (simulated)", x = fx, y = sim, style = "points" }
    series[#series + 1] = { label = model.name:upper() .. ", Yang eq " .. (model.name == "cva" and "36" or "37"), x = fx, y = closed }
  end
  rep:table { id = "holding", caption = "Holding loss at mid-stroke (the CVA's source: its engine-driven pump, simulated)",
              header = { "actuator", "force", "loss", "with source", "Yang eqs 36-37", "equilibrium" },
              units = { nil, "kN", "W", "W", "W", "W" }, format = { nil, "%.0f", "%.1f", "%.1f", "%.1f", "%.1f" }, rows = rows }
  rep:figure { id = "holding", caption = "Holding loss against the force (Fig 25)",
               plot = { xlabel = "holding force [kN]", panels = { { ylabel = "power loss [W]", series = series } } } }
  return rep:write()
end

local M = { study = study, print_tables = print_tables, write_report = write_report, models = models,
            sensitivity = sensitivity }
if ... == "yang2024_study" then return M end

test.procedure("Yang 2024: blind predictions with the actuators calibrated on (a)", function(t)
  t:truth("YS-CAL", "both actuators carry the calibrated set (examples/yang2024_calibrated.lua)",
          yeha.calibrated and ycva.calibrated)
  local res, raw = study()
  for _, model in ipairs(models) do
    local r = raw[model.name]
    for i, s in ipairs(r.ls) do
      local tag = model.name:upper() .. "-" .. yt.spectrum[i].id
      t:truth("YS-RUN-" .. tag, "load spectrum " .. tag .. " ran", s.error == nil, s.error)
      if not s.error then
        t:max("YS-BAL-" .. tag, "energy balance residual, " .. tag, math.abs(s.balance_relative), 1e-4)
        -- the work of the motion made: F0 |V1| cos(arg V1 - 90 deg)/2 with v's fundamental
        t:near("YS-POUT-" .. tag, "output = the work of v's fundamental against the load, " .. tag .. " (W)",
               s.output, s.output_fundamental, 0.01 * s.output_fundamental)
      end
    end
    for i, x in ipairs(r.hold) do
      local tag = string.format("%s-%.0fkN", model.name:upper(), x.force / 1e3)
      t:truth("YS-HOLD-RUN-" .. tag, "holding " .. tag .. " ran and has an equilibrium", x.error == nil and x.equilibrium ~= nil,
              x.error or x.equilibrium_error)
      if x.error == nil and x.equilibrium then
        -- at rest the rod's break-away friction (377 N, Table 11) carries part
        -- of the load, whichever way it stuck: the pressures lie between the
        -- equilibria under F - 377 N and F + 377 N, and so do the losses they
        -- drive (to 1 % and 0.2 W of what the hold has not settled).  A CVA's
        -- spool may rest anywhere that keeps the stuck rod's force within the
        -- friction: its throttling of the leakage flow depends on that
        -- history, and is left out of the comparison.
        local function driven(y) return y.loss - (y.losses.valve_throttling or 0) end
        local band = model.mod.actuator:holding { forces = { x.force - 377, x.force + 377 }, simulate = false }
        local lo = math.min(driven(band[1].equilibrium), driven(band[2].equilibrium))
        local hi = math.max(driven(band[1].equilibrium), driven(band[2].equilibrium))
        t:near("YS-HOLD-EQ-" .. tag, "holding loss (less the valve's throttling) within the equilibria under F -+ the " ..
               "break-away force, " .. tag .. " (W)", driven(x), 0.5 * (lo + hi), 0.5 * (hi - lo) + 0.01 * hi + 0.2)
      end
    end
    local losses = {}
    for i, h in ipairs(res.holding[model.name]) do losses[i] = h.loss_with_source_W end
    if model.name == "eha" then
      -- Fig 25: the EHA's loss grows with the force (the pump's leakage and the motor's copper)
      local rises = true
      for i = 2, #losses do rises = rises and losses[i] > losses[i - 1] end
      t:truth("YS-HOLD-RISE", "the EHA's holding loss rises with the force", rises)
    else
      -- Fig 25: the CVA's, from its EDP on, barely changes: the EDP leaks at the constant supply pressure
      -- whatever the force; only the cylinder's leakage grows with it
      local lo, hi = math.huge, -math.huge
      for _, l in ipairs(losses) do lo, hi = math.min(lo, l), math.max(hi, l) end
      t:max("YS-HOLD-FLAT", "the CVA's holding loss with its EDP: spread (max - min) / max", (hi - lo) / hi, 0.1)
    end
    for _, c in ipairs(yt.spectrum) do
      local o = res.load_spectrum_rig[model.name][c.id]
      local tag = model.name:upper() .. "-" .. c.id
      t:truth("YS-RIG-RUN-" .. tag, "load spectrum " .. tag .. " on the rig ran", o ~= eha.json_null,
              res.load_spectrum_rig[model.name][c.id .. "_reason"])
      if o ~= eha.json_null then
        t:max("YS-RIG-BAL-" .. tag, "energy balance on the rig, " .. tag, math.abs(o.energy_balance_relative), 1e-4)
        -- Table 5's gains hold the force within 1.5 % of its amplitude where the actuator follows ((e): the EHA does not)
        if c.id ~= "e" then
          t:max("YS-RIG-FORCE-" .. tag, "the rig's largest force error, % of F0, " .. tag, o.force_error_pct, 1.5)
        end
      end
    end
    local m = r.mission
    t:truth("YS-MISSION-" .. model.name:upper(), model.name:upper() .. " mission ran", m.error == nil, m.error)
    t:near("YS-MISSION-SRC-" .. model.name:upper(), model.name:upper() .. " mission efficiency with the source",
           m.efficiency_with_source, m.efficiency * eta_source(model), 1e-12)
  end
  -- Fig 25: at the largest force the EHA loses more holding than the CVA with its EDP ("even exceeding"),
  -- compared as Yang does: the EHA from its drive on (eq 37), the CVA with its pump (eq 36)
  local he, hc = res.holding.eha, res.holding.cva
  t:truth("YS-HOLD-CROSS", string.format("at %.0f kN the EHA's holding loss (%.0f W) exceeds the CVA's with its EDP (%.0f W)",
          he[#he].force_kN, he[#he].loss_W, hc[#hc].loss_with_source_W), he[#he].loss_W > hc[#hc].loss_with_source_W)
  -- Fig 28: the pipeline loss falls with the lines' diameters and rises with their lengths and the flow
  local sc = res.sensitivity.cva
  t:truth("YS-SENS-LINES", "CVA pipeline loss: negative to d_p1, d_p2; positive to l_p1, l_p2, q_t",
          sc.d_p1.outputs.pipeline_loss.mean < 0 and sc.d_p2.outputs.pipeline_loss.mean < 0 and
          sc.l_p1.outputs.pipeline_loss.mean > 0 and sc.l_p2.outputs.pipeline_loss.mean > 0 and
          sc.q_t.outputs.pipeline_loss.mean > 0)
  t:truth("YS-SENS-THROTTLE", "CVA throttling loss: positive to p_s and q_t, negative to dp",
          sc.p_s.outputs.throttling_loss.mean > 0 and sc.q_t.outputs.throttling_loss.mean > 0 and
          sc.dp.outputs.throttling_loss.mean < 0)
  -- Fig 29: the EHA's pump and motor losses rise with n_p and dp
  local se = res.sensitivity.eha
  t:truth("YS-SENS-EHA", "EHA pump and motor losses: positive to n_p and dp",
          se.n_p.outputs.pump_loss.mean > 0 and se.dp.outputs.pump_loss.mean > 0 and
          se.n_p.outputs.motor_loss.mean > 0 and se.dp.outputs.motor_loss.mean > 0)
  print_tables(res)
  local path = eha.write_json("results.json", res)
  t:truth("YS-JSON", "results.json written (" .. tostring(path) .. ")", path ~= nil)
  local md, failures = write_report(res, raw)
  t:truth("YS-REPORT", "the report written (" .. tostring(md) .. ")", md ~= nil, failures)
  for _, f in ipairs(failures or {}) do t:note(f.file .. " not drawn: " .. tostring(f.reason)) end
end)

return M
