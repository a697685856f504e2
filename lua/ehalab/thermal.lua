-- ehalab.thermal: the thermal rating of an EHA (Frischemeier 3.3, eqs 5-7):
-- the largest energy the duty cycles dissipate, the heat economy of the
-- whole actuator and the cooling surface the accumulator must give.  The
-- numbers are src/design/thermal.c's (the equations and the readings of the
-- paper's garbled extraction are written at the top of thermal.h); this file
-- reads the duty points and the data with their units and writes the sheet.
--   local thermal = require "ehalab.thermal"
--   thermal.accumulator{ duty = { ... }, alpha_acc =, kappa_loss =, c_f =, mass =,
--                        theta_env_max =, theta_fluid_max =, t_op =, alpha_eha =, area_eha = }
-- See ehalab-lua(7), DESIGN, "Thermal rating".
local core = require "ehalab.core"

local M = {}
local Rating = {}
Rating.__index = Rating

local C0 = 273.15   -- 0 degC in K, for the sheet

-- raised at the line of the script that called thermal.accumulator: `level`
-- counts from the function that calls fail (1), as in ehalab/design.lua
local function fail(level, fmt, ...) error(string.format(fmt, ...), level + 1) end

local function si(v, unit, what, level)
  if v == nil then return nil end
  local ok, x = pcall(core.units.si, v, unit)
  if not ok then fail(level + 1, "thermal: %s: %s", what, (tostring(x):gsub("^units%.si: ", ""))) end
  return x
end

local function need(v, unit, what, example, level)
  if v == nil then fail(level + 1, "thermal: %s is required (e.g. %s)", what, example) end
  local x = si(v, unit, what, level + 1)   -- not a tail call: the levels count this frame
  return x
end

-- a temperature; a bare number is kelvin (SI), so that 40 meant as degC is refused rather than read as 40 K
local function temperature(v, what, example, level)
  local x = need(v, "K", what, example, level + 1)
  if type(v) == "number" and x < 150 then
    fail(level + 1, "thermal: %s = %g is a bare number, read as %g K (SI, %.2f degC): a temperature in degC needs "
         .. "its unit (e.g. %s)", what, v, x, x - C0, example)
  end
  return x
end

local function known(t, keys, what, level)
  for k in pairs(t) do
    local okk = false
    for _, name in ipairs(keys) do okk = okk or k == name end
    if not okk then
      fail(level + 1, "thermal: %s: unknown field '%s' (known: %s)", what, tostring(k), table.concat(keys, ", "))
    end
  end
end

local function is_result(r)
  if type(r) ~= "userdata" then return false end
  local ok, s = pcall(tostring, r)
  return ok and s:find("^ehalab%.Result") ~= nil
end

-- the energies of a run by kind, over the whole run (the ledger's) or over [t0, t1]
-- (from the running integrals E_<term>, linear between samples)
local function run_energies(r, t0, t1)
  local e = { input = 0, output = 0, loss = 0, stored = 0 }
  if t0 == nil then
    local b = r.balance
    e.input, e.output, e.loss, e.stored = b.input, b.output, b.loss, b.stored
    return e
  end
  for _, term in ipairs(r.ledger) do
    local name = "E_" .. term.name
    e[term.kind] = e[term.kind] + (r:value(name, t1) - r:value(name, t0))
  end
  return e
end

--[[
A duty point (eq 5's operating point i) as { dE, time, input, output, loss, stored, source, name }:
  { input_power =, output_power = 0, time = }   dE = (P_in - P_out) T_op,i
  { result = r }                                the whole run: dE = the ledger's input less output energy
  { result = r, from =, to = }                  the window [from, to] (either defaults to the run's end)
The energy of a run is its input less its output (eq 5's integrand P_mot - F xdot
over the run), which is the losses plus what the stores kept: the fluid's
compression, the kinetic and magnetic energy still in the actuator at the
end.  They stay inside it and are either given back or dissipated later, so
counting them as heat errs on the safe side, and the number does not depend
on the ledger's residual.  The losses alone are in per_point[i].loss.
]]
local function read_point(p, i, level)
  local what = string.format("duty[%d]", i)
  if type(p) ~= "table" then fail(level + 1, "thermal: %s must be a table, got a %s", what, type(p)) end
  if p.result ~= nil then
    known(p, { "result", "from", "to", "name" }, what, level + 1)
    local r = p.result
    if not is_result(r) then
      fail(level + 1, "thermal: %s.result must be a run's result (act:step{...}, act:run{...}), got a %s", what, type(r))
    end
    local t_start, t_end = r:min("t"), r:final("t")
    local from, to = si(p.from, "s", what .. ".from", level + 1), si(p.to, "s", what .. ".to", level + 1)
    local window = from ~= nil or to ~= nil
    from, to = from or t_start, to or t_end
    if not (from >= t_start and to <= t_end and to > from) then
      fail(level + 1, "thermal: %s: the window from %g s to %g s is out of range (accepted: %g s <= from < to <= %g s, "
           .. "the run)", what, from, to, t_start, t_end)
    end
    local e = run_energies(r, window and from or nil, to)
    return { dE = e.input - e.output, time = to - from, input = e.input, output = e.output, loss = e.loss,
             stored = e.stored, source = window and "window" or "result", name = p.name, from = from, to = to }
  end
  known(p, { "input_power", "output_power", "time", "name" }, what, level + 1)
  local P_in = need(p.input_power, "W", what .. ".input_power", "\"2 kW\"", level + 1)
  local P_out = si(p.output_power or 0, "W", what .. ".output_power", level + 1)
  local T = need(p.time, "s", what .. ".time", "\"60 s\"", level + 1)
  if P_out > P_in then
    fail(level + 1, "thermal: %s: output_power = %g W exceeds input_power = %g W (accepted: output <= input: an "
         .. "efficiency above 1 dissipates nothing)", what, P_out, P_in)
  end
  if not (T > 0) then fail(level + 1, "thermal: %s.time = %g s is out of range (accepted: > 0)", what, T) end
  return { dE = (P_in - P_out) * T, time = T, input = P_in * T, output = P_out * T, source = "powers", name = p.name }
end

--[[
thermal.accumulator{ duty = { point, ... }, alpha_acc =, kappa_loss =, c_f =, mass =,
                     theta_env_max =, theta_fluid_max =, t_op = (default: the worst point's time),
                     alpha_eha =, area_eha = (optional, together: a design to check) }
]]
function M.accumulator(spec)
  local L = 2    -- the level of the caller of thermal.accumulator, seen from here
  if type(spec) ~= "table" then fail(L, "thermal.accumulator: takes a table { duty = {...}, ... }, got a %s", type(spec)) end
  known(spec, { "duty", "alpha_eha", "area_eha", "alpha_acc", "kappa_loss", "c_f", "mass", "theta_env_max",
                "theta_fluid_max", "t_op" }, "options", L)
  if type(spec.duty) ~= "table" then
    fail(L, "thermal: 'duty' must be a list of operating points ({ input_power =, output_power =, time = } or "
         .. "{ result = r [, from =, to = ] }), got a %s", type(spec.duty))
  end
  if #spec.duty == 0 then fail(L, "thermal: the duty list is empty: eq 5 needs at least one operating point") end
  local points, cpoints = {}, {}
  for i, p in ipairs(spec.duty) do
    points[i] = read_point(p, i, L)
    cpoints[i] = { dE = points[i].dE, time = points[i].time }
  end
  local kappa = spec.kappa_loss
  if kappa == nil then fail(L, "thermal: kappa_loss (the accumulator's share of the heat to the environment, (0, 1]) is required") end
  kappa = si(kappa, "%", "kappa_loss", L)
  local inp = {
    points = cpoints,
    alpha_acc = need(spec.alpha_acc, "W/(m^2*K)", "alpha_acc", "\"12 W/(m^2*K)\"", L),
    kappa = kappa,
    c_f = need(spec.c_f, "J/(kg*K)", "c_f", "\"900 J/(kg*K)\"", L),
    mass = need(spec.mass, "kg", "mass", "\"12 kg\"", L),
    theta_env = temperature(spec.theta_env_max, "theta_env_max", "\"55 degC\"", L),
    theta_fluid = temperature(spec.theta_fluid_max, "theta_fluid_max", "\"120 degC\"", L),
    t_op = si(spec.t_op, "s", "t_op", L),
    alpha_eha = si(spec.alpha_eha, "W/(m^2*K)", "alpha_eha", L),
    area_eha = si(spec.area_eha, "m^2", "area_eha", L),
  }
  local o, why = core._thermal(inp)
  if not o then fail(L, "%s", why) end
  for i, p in ipairs(points) do
    p.power = o.points[i].power
    p.t_reach = o.points[i].t_reach
  end
  local res = setmetatable({
    dE_loss_max = o.dE_max, worst = o.worst, area_acc = o.area_acc, self_sufficient = o.self_sufficient,
    per_point = points, dtheta = o.dtheta, t_op = o.t_op, t_op_given = inp.t_op ~= nil,
    heat_capacity = o.heat_capacity, bracket = o.bracket, alpha_area_required = o.alphaA_req,
    theta_env_max = inp.theta_env, theta_fluid_max = inp.theta_fluid, inputs = inp,
  }, Rating)
  if o.has_design then
    res.alpha_area, res.energy_capacity, res.theta_end = o.alphaA, o.E_cap, o.theta_end
    res.t_spread, res.t_reach, res.reach_point, res.power_carried = o.t_spread, o.t_reach, o.reach_point, o.p_carry
  end
  res.sheet = res:_sheet()
  return res
end

local function label(p, i)
  return p.name and string.format("point %d (%s)", i, p.name) or string.format("point %d", i)
end

-- the sheet: { quantity, value, unit, equation } rows, as ehalab.design's
function Rating:_sheet()
  local rows, inp = {}, self.inputs
  local function add(q, v, unit, eq) rows[#rows + 1] = { q, v, unit, eq } end
  for i, p in ipairs(self.per_point) do
    local how
    if p.source == "powers" then
      how = string.format("eq 5: (P_in - P_out) T_op = (%.4g - %.4g) W x %.4g s", p.input / p.time, p.output / p.time, p.time)
    elseif p.source == "result" then
      how = string.format("eq 5: the run's input less output energy (ledger), %.4g s", p.time)
    else
      how = string.format("eq 5: input less output energy from %.4g s to %.4g s (E_ channels)", p.from, p.to)
    end
    add(label(p, i) .. ": dissipated energy", p.dE * 1e-3, "kJ", how)
  end
  add("largest dissipated energy dE_loss,max", self.dE_loss_max * 1e-3, "kJ",
      string.format("eq 5: the largest, %s", label(self.per_point[self.worst], self.worst)))
  add("environment Theta_env,max", self.theta_env_max - C0, "degC", "requirement")
  add("fluid Theta_fluid,max", self.theta_fluid_max - C0, "degC", "requirement")
  add("temperature difference dTheta_min", self.dtheta, "K", "Theta_fluid,max - Theta_env,max (3.3)")
  add("operating time T*_op", self.t_op, "s", self.t_op_given and "given" or "the worst point's T_op,i")
  add("heat capacity c_f m_EHA", inp.c_f * inp.mass * 1e-3, "kJ/K", string.format("%.4g J/(kg K) x %.4g kg", inp.c_f, inp.mass))
  add("heat stored up to Theta_fluid,max", self.heat_capacity * 1e-3, "kJ", "eq 6, 2nd term: c_f m_EHA dTheta_min")
  add("heat to give to the environment", self.bracket * 1e-3, "kJ",
      self.self_sufficient and "dE_loss,max - c_f m dTheta_min <= 0: the heat capacity suffices"
      or "eq 7's bracket: dE_loss,max - c_f m dTheta_min")
  add("required alpha_EHA A_EHA", self.alpha_area_required, "W/K",
      self.self_sufficient and "none: the heat capacity suffices" or "eq 6 solved: 2 [dE - c_f m dTheta] / (dTheta T*_op)")
  add("accumulator cooling surface A_Acc", self.area_acc, "m^2", self.self_sufficient
      and "none (eq 7's bracket <= 0)"
      or string.format("eq 7: 2 kappa [dE - c_f m dTheta] / (alpha_Acc dTheta T*_op), kappa = %.3g, alpha_Acc = %.4g W/(m^2 K)",
                       inp.kappa, inp.alpha_acc))
  if self.alpha_area then
    add("alpha_EHA A_EHA of the design", self.alpha_area, "W/K",
        string.format("%.4g W/(m^2 K) x %.4g m^2", inp.alpha_eha, inp.area_eha))
    add("heat the design takes in T*_op", self.energy_capacity * 1e-3, "kJ", "eq 6's right-hand side")
    add("temperature at the end of T*_op", self.theta_end - C0, "degC",
        "eq 6 solved for dTheta: dE / (alpha A T*_op / 2 + c_f m)")
    add("least time to dissipate dE_loss,max", self.t_spread, "s", self.self_sufficient and "none: the heat capacity suffices"
        or "eq 6 solved for T*_op, dE fixed: 2 [dE - c_f m dTheta] / (alpha A dTheta)")
    add("loss power carried below the limit", self.power_carried, "W", "alpha A dTheta_min / 2 (eq 6's linear rise)")
    add("time to Theta_fluid,max", self.t_reach, "s", self.reach_point
        and string.format("eq 6 with dE = P T*_op at %s's mean %.4g W: c_f m dTheta / (P - alpha A dTheta / 2)",
                          label(self.per_point[self.reach_point], self.reach_point), self.per_point[self.reach_point].power)
        or "never: every point's mean loss power <= alpha A dTheta / 2")
  end
  return rows
end

-- the sheet as an aligned text table
function Rating:text()
  local rows = {}
  for i, r in ipairs(self.sheet) do rows[i] = { r[1], string.format("%.4g", r[2]), r[3], r[4] } end
  return require("ehalab").text_table { header = { "quantity", "value", "unit", "from" }, rows = rows }
end

return M
