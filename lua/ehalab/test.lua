-- ehalab.test: test procedures with requirement ids.
--
--   local test = require "ehalab.test"
--   test.procedure("step responses", function(t)
--     local r = act:step{ to = "50 mm" }
--     t:max("EHA-DYN-01", "settling time, 50 mm step", r.metrics.settling_time, "1 s")
--   end)
--
-- A check passes or fails; a failing check reports the measured value, the
-- limit and the requirement id.  `ehalab test FILE...` runs every procedure
-- the files register and prints TAP; `ehalab run` runs them at the end of the
-- script and prints PASS/FAIL lines.  See ehalab-lua(7).
local core = require "ehalab.core"
local units = core.units

local M = {}
local procedures = {}

-- a limit is a number (SI) or a string with units; the unit is also how the
-- measured value is shown.  Returns the SI value, the unit as written (nil
-- for a number) and its dimension as an SI unit ("s", "kg", "1"; nil for a
-- number: SI of whatever the value is)
local function limit_of(x, what)
  if type(x) == "number" then return x, nil, nil end
  if type(x) ~= "string" then
    error(string.format("%s: a limit must be a number (SI) or a string with units, got a %s", what, type(x)), 4)
  end
  local ok, v, dim = pcall(units.parse, x)
  if not ok then error(string.format("%s: limit %q: %s", what, x, v), 4) end
  local unit = x:match("^%s*[-+]?[%d%.]+[eE]?[-+]?%d*%s*(.-)%s*$")
  return v, unit ~= "" and unit or nil, unit ~= "" and dim or nil
end

-- the dimension of a unit ("mm" -> "m"), raising with `what` when it is not one
local function dim_of_unit(unit, what, level)
  if type(unit) ~= "string" or unit == "" then
    error(string.format("%s: the value's unit must be a string such as \"s\" or \"mm\", got %s", what, tostring(unit)), level)
  end
  local ok, _, dim = pcall(units.parse, "1 " .. unit)
  if not ok then error(string.format("%s: the value's unit %q: %s", what, unit, _), level) end
  return dim
end

--[[
The dimension rule.  A value is a plain number in SI; its dimension is known
when the check states the value's unit (the last argument: t:max(id, what,
v, "2 s", "s")), or when the value came from a result as it is (r.metrics.*,
r:final, r:max, r:min: see lx_note_unit).  Every limit given with units must
then have that dimension; the limits of one check must agree with each other
in any case.  A limit "1 kg" for a settling time is refused, not compared.
]]
local function check_dims(id, value, unit, limits)
  local vdim, vsrc
  if unit ~= nil then
    vdim, vsrc = dim_of_unit(unit, id, 4), string.format("stated as %q", unit)   -- 4: the script's line
  else
    vdim, vsrc = core._unit_of(value)
  end
  local first
  for _, l in ipairs(limits) do
    if l.dim then
      if vdim and l.dim ~= vdim then
        error(string.format("%s: the limit %q is in %s, but the value is in %s (%s): a limit must have the " ..
                            "value's dimension", id, l.text, l.dim, vdim, vsrc), 3)
      end
      if first and l.dim ~= first.dim then
        error(string.format("%s: the limits %q (%s) and %q (%s) have different dimensions", id, first.text,
                            first.dim, l.text, l.dim), 3)
      end
      first = first or l
    end
  end
  return unit
end

local function show(v, unit)
  if type(v) ~= "number" then return tostring(v) end
  if v ~= v then return "not reached (NaN)" end
  if unit then return string.format("%.5g %s", units.to(v, unit), unit) end
  return string.format("%.5g", v)
end

local Proc = {}
Proc.__index = Proc

local function record(self, id, what, ok, measured, limit, detail)
  if type(id) ~= "string" or id == "" then error("check: the first argument is the requirement id (a string)", 3) end
  if type(what) ~= "string" then error("check: the second argument describes what is checked (a string)", 3) end
  self.checks = self.checks + 1
  if not ok then self.failed = self.failed + 1 end
  core._report{ procedure = self.name, id = id, what = what, ok = ok, measured = measured, limit = limit,
                detail = detail }
  return ok
end

local function is_number(v) return type(v) == "number" and v == v end

-- t:max(id, what, value, limit [, unit]): value <= limit; unit: the value's (SI value, checked dimension)
function Proc:max(id, what, value, limit, vunit)
  local l, unit, dim = limit_of(limit, id)
  unit = check_dims(id, value, vunit, { { dim = dim, text = limit } }) or unit
  local ok = is_number(value) and value <= l
  return record(self, id, what, ok, show(value, unit), "<= " .. show(l, unit))
end

-- t:min(id, what, value, limit [, unit]): value >= limit
function Proc:min(id, what, value, limit, vunit)
  local l, unit, dim = limit_of(limit, id)
  unit = check_dims(id, value, vunit, { { dim = dim, text = limit } }) or unit
  local ok = is_number(value) and value >= l
  return record(self, id, what, ok, show(value, unit), ">= " .. show(l, unit))
end

-- t:within(id, what, value, lo, hi [, unit]): lo <= value <= hi
function Proc:within(id, what, value, lo, hi, vunit)
  local a, unit, da = limit_of(lo, id)
  local b, unit2, db = limit_of(hi, id)
  unit = check_dims(id, value, vunit, { { dim = da, text = lo }, { dim = db, text = hi } }) or unit or unit2
  if a > b then error(string.format("%s: band [%s, %s] is empty", id, show(a, unit), show(b, unit)), 2) end
  local ok = is_number(value) and value >= a and value <= b
  return record(self, id, what, ok, show(value, unit), string.format("in [%s, %s]", show(a, unit), show(b, unit)))
end

-- t:near(id, what, value, target, tolerance [, unit]): |value - target| <= tolerance
function Proc:near(id, what, value, target, tol, vunit)
  local c, unit, dc = limit_of(target, id)
  local d, unit2, dd = limit_of(tol, id)
  unit = check_dims(id, value, vunit, { { dim = dc, text = target }, { dim = dd, text = tol } }) or unit or unit2
  local ok = is_number(value) and math.abs(value - c) <= d
  return record(self, id, what, ok, show(value, unit), string.format("%s +- %s", show(c, unit), show(d, unit)))
end

-- t:truth(id, what, condition [, detail]): a yes/no requirement
function Proc:truth(id, what, cond, detail)
  return record(self, id, what, cond and true or false, cond and "yes" or "no", "yes", detail)
end

-- ---------------------------------------------------------- Bode bounds
--
-- A Bode (act:bode{...} or lin:bode{...}: frequency[], gain_db[], phase[])
-- against a bound in the Bode plane.  Each check looks at every frequency
-- the Bode has inside the bound's range and reports the worst one: its
-- frequency, the value there and the limit there.

-- a frequency of a bound: a number in Hz or a string in Hz ("4 Hz", "0.5 kHz");
-- an angular rate ("25 rad/s", "rpm") is refused rather than guessed
local function hz_of(x, what)
  if type(x) == "number" then return x end
  local v, unit = limit_of(x, what)
  if not (unit and unit:match("Hz$")) then
    error(string.format("%s: give the bound's frequency in Hz (\"4 Hz\" or a number), got %q", what, tostring(x)), 4)
  end
  return v
end

local function check_bode(bode, id)
  if type(bode) ~= "table" or type(bode.frequency) ~= "table" or type(bode.gain_db) ~= "table" then
    error(id .. ": the third argument must be a Bode (act:bode{...} or lin:bode{...})", 3)
  end
end

-- a bound through points { {f, value}, ... } (f in Hz or a string, value in
-- dB or degrees), linear in log10 f between them; nil outside their range
local function bound_at(points, f)
  for k = 1, #points - 1 do
    local f1, f2 = points[k][1], points[k + 1][1]
    if f >= f1 and f <= f2 then
      local a = (math.log(f, 10) - math.log(f1, 10)) / (math.log(f2, 10) - math.log(f1, 10))
      return points[k][2] + a * (points[k + 1][2] - points[k][2])
    end
  end
  return nil
end

local function read_points(points, id, what)
  if type(points) ~= "table" or #points < 2 then
    error(string.format("%s: %s needs 'points' = { {f, value}, ... } with at least 2 points", id, what), 3)
  end
  local out = {}
  for k, p in ipairs(points) do
    if type(p) ~= "table" or type(p[2]) ~= "number" then
      error(string.format("%s: point %d must be { frequency, value }", id, k), 3)
    end
    local f = hz_of(p[1], id)
    if not (f > 0) or (k > 1 and not (f > out[k - 1][1])) then
      error(string.format("%s: the bound's frequencies must be > 0 and increasing (point %d: %s)", id, k, tostring(p[1])), 3)
    end
    out[k] = { f, p[2] }
  end
  return out
end

-- the worst margin of series (gain_db or phase) against bound(f); upper: value <= bound
local function worst_against(self, id, what, bode, series, bound, upper, unit, label)
  local worst, wf, wv, wl
  for k, f in ipairs(bode.frequency) do
    local b = bound(f)
    local v = series[k]
    if b ~= nil then
      local margin = upper and (b - v) or (v - b)
      if v ~= v then margin = -math.huge end
      if worst == nil or margin < worst then worst, wf, wv, wl = margin, f, v, b end
    end
  end
  if worst == nil then
    error(string.format("%s: no frequency of the Bode lies inside the bound's range", id), 3)
  end
  local measured = string.format("worst at %.4g Hz: %.4g %s", wf, wv, unit)
  local limit = string.format("%s %.4g %s at %.4g Hz (%s)", upper and "<=" or ">=", wl, unit, wf, label)
  return record(self, id, what, worst >= 0, measured, limit)
end

-- t:bode_upper(id, what, bode, { corner = "4 Hz", slope = -12, level = 0 }):
-- gain <= level dB up to the corner, then falling by slope dB per decade
-- (Frischemeier Fig. 4b's upper bound h_u, valid for every amplitude)
function Proc:bode_upper(id, what, bode, bound)
  check_bode(bode, id)
  if type(bound) ~= "table" or bound.corner == nil or type(bound.slope) ~= "number" then
    error(id .. ": bode_upper needs { corner = \"4 Hz\", slope = -12 (dB per decade), level = 0 (dB) }", 2)
  end
  local fc, slope, level = hz_of(bound.corner, id), bound.slope, bound.level or 0
  local function at(f) return f <= fc and level or level + slope * math.log(f / fc, 10) end
  return worst_against(self, id, what, bode, bode.gain_db, at, true, "dB",
                       string.format("%g dB, %g dB/decade from %.4g Hz", level, slope, fc))
end

-- t:bode_lower(id, what, bode, { points = { {f, dB}, ... } }): gain >= the
-- bound inside its frequency range (one of h_s, h_m, h_l: see amplitude_class)
function Proc:bode_lower(id, what, bode, bound)
  check_bode(bode, id)
  local pts = read_points(type(bound) == "table" and bound.points, id, "bode_lower")
  return worst_against(self, id, what, bode, bode.gain_db, function(f) return bound_at(pts, f) end, false, "dB",
                       "lower gain bound" .. (bound.class and (", " .. bound.class .. " amplitudes") or ""))
end

-- t:bode_phase(id, what, bode, { points = { {f, deg}, ... } }): phase >= the
-- bound (a largest phase lag) inside its frequency range
function Proc:bode_phase(id, what, bode, bound)
  check_bode(bode, id)
  if type(bode.phase) ~= "table" then error(id .. ": the Bode has no phase", 2) end
  local pts = read_points(type(bound) == "table" and bound.points, id, "bode_phase")
  return worst_against(self, id, what, bode, bode.phase, function(f) return bound_at(pts, f) end, false, "deg",
                       "phase bound")
end

-- test.amplitude_class(fraction of the stroke) -> "small" (below 2 %),
-- "medium" (2 % to 5 %) or "large": the amplitude classes of Frischemeier
-- section 2, whose lower bounds h_s, h_m, h_l differ (1 % to 2 %, where he
-- names none, counts as small: the wider bound)
function M.amplitude_class(fraction)
  if type(fraction) ~= "number" or not (fraction > 0) then
    error("amplitude_class: the amplitude as a fraction of the stroke (a number > 0)", 2)
  end
  if fraction < 0.02 then return "small" end
  if fraction <= 0.05 then return "medium" end
  return "large"
end

-- --------------------------------------------------- step requirement bands
--
-- Frischemeier section 2, Fig 4 a: a band for the command step response --
-- rise time, overshoot, settling time and steady-state error -- tested with
-- steps of 5, 10 and 25 % of half the stop-to-stop stroke, unloaded and
-- under a stated load ([2], the ARP he cites).

local band_known = { rise_time = true, overshoot = true, settling_time = true, steady_state_error = true, band = true }

-- the limits of a band, SI: overshoot in %, the steady-state error a length or a share of the step ("2 %")
local function read_band(limits, id)
  if type(limits) ~= "table" then error(id .. ": step_bands needs limits = { rise_time =, overshoot =, settling_time =, "
                                        .. "steady_state_error =, band = }", 4) end
  for k in pairs(limits) do
    if not band_known[k] then error(string.format("%s: step_bands: unknown limit '%s' (known: rise_time, overshoot, "
                                                  .. "settling_time, steady_state_error, band)", id, tostring(k)), 4) end
  end
  -- each limit in its own dimension: a time, a share, a length
  local function get(name, want, text)
    local v, _, dim = limit_of(limits[name], id)
    if dim ~= nil and dim ~= want then
      error(string.format("%s: step_bands: %s = %q is in %s, it must be %s", id, name, limits[name], dim, text), 4)
    end
    return v
  end
  local b = {}
  if limits.rise_time ~= nil then b.rise_time = get("rise_time", "s", "a time (\"0.1 s\")") end
  if limits.settling_time ~= nil then b.settling_time = get("settling_time", "s", "a time (\"0.3 s\")") end
  if limits.overshoot ~= nil then b.overshoot = get("overshoot", "1", "a number of per cent (5)") end
  local e = limits.steady_state_error
  if type(e) == "string" and e:find("%%") then b.sse_share = get("steady_state_error", "1", "a length or a share")
  elseif e ~= nil then b.sse = get("steady_state_error", "m", "a length (\"0.1 mm\") or a share (\"2 %\")") end
  b.band = limits.band and get("band", "1", "a share (0.02 or \"2 %\")") or 0.02
  return b
end

--[[
test.step_band(limits, t_end): the band of Fig 4 a as two curves of the
response normalised to its step (y / step), for drawing: the upper edge
1 + overshoot/100 until the settling time, 1 + the smaller of band and
overshoot/100 after; the lower edge
0 until the rise time, 0.9 (the rise's 90 % level) until the settling time,
1 - band after.  Returns { t = {...}, lo = {...}, hi = {...} }.
]]
function M.step_band(limits, t_end)
  local b = read_band(limits, "step_band")
  local tr, ts = b.rise_time or 0, b.settling_time or t_end
  local hi_before = 1 + (b.overshoot or 100 * b.band) / 100
  local t = { 0, tr, tr, ts, ts, t_end }
  local lo = { 0, 0, 0.9, 0.9, 1 - b.band, 1 - b.band }
  -- after the settling time the response stays within the band, and never above the overshoot limit
  local hi_after = 1 + math.min(b.band, (b.overshoot or 100 * b.band) / 100)
  local hi = { hi_before, hi_before, hi_before, hi_before, hi_after, hi_after }
  if b.rise_time == nil then lo[3], lo[4] = 0, 0 end
  return { t = t, lo = lo, hi = hi }
end

--[[
t:step_bands(act, { id = "SB", shares = { 0.05, 0.10, 0.25 }, stroke = <the cylinder's>, load = F,
                    duration = "2 s", limits = { rise_time =, overshoot =, settling_time =,
                    steady_state_error =, band = 0.02 } })
Steps of each share of half the stroke from mid-stroke, unloaded and, with
`load`, under it; every limit checked with the id ID-<share %>-U|L-RISE,
-OS, -SETTLE, -SSE.  The metrics are act:step's (rise 10-90 %, overshoot in
% of the step, settling into the band around the command, steady-state
error the command less the final position).  Returns the runs:
{ { share, loaded, to, result }, ... }.
]]
function Proc:step_bands(act, spec)
  local id = type(spec) == "table" and spec.id or "SB"
  if type(spec) ~= "table" then error("step_bands(act, { limits = {...}, ... })", 2) end
  local b = read_band(spec.limits, id)
  local stroke = spec.stroke and limit_of(spec.stroke, id) or act:spec().cylinder.stroke
  local shares = spec.shares or { 0.05, 0.10, 0.25 }
  local cases = { { loaded = false, load = nil } }
  if spec.load ~= nil then cases[2] = { loaded = true, load = spec.load } end
  local runs = {}
  for _, share in ipairs(shares) do
    for _, c in ipairs(cases) do
      local to = share * stroke / 2
      local tag = string.format("%s-%g-%s", id, 100 * share, c.loaded and "L" or "U")
      local label = string.format("%g %% step (%.4g mm)%s", 100 * share, to * 1e3, c.loaded and ", loaded" or ", unloaded")
      local r, msg = act:step { to = to, load = c.load, duration = spec.duration or "2 s", settling = b.band }
      if not r then
        record(self, tag .. "-RUN", label .. " ran", false, tostring(msg), "a complete run")
      else
        local m = r.metrics
        if b.rise_time then self:max(tag .. "-RISE", "rise time, " .. label, m.rise_time, b.rise_time) end
        if b.overshoot then self:max(tag .. "-OS", "overshoot in %, " .. label, m.overshoot, b.overshoot) end
        if b.settling_time then self:max(tag .. "-SETTLE", "settling time, " .. label, m.settling_time, b.settling_time) end
        local sse = b.sse or (b.sse_share and b.sse_share * to)
        if sse then self:max(tag .. "-SSE", "steady-state error, " .. label, math.abs(m.steady_state_error), sse) end
        runs[#runs + 1] = { share = share, loaded = c.loaded, to = to, result = r }
      end
    end
  end
  return runs
end

-- t:note(...): a line in the report (a TAP comment under `ehalab test`)
function Proc:note(...)
  print(...)
end

-- test.nothing_to_test(reason): this file has no checks on purpose (a
-- library of procedures, a study run elsewhere).  `ehalab test` fails a run
-- in which no check was made; with this it prints "1..0 # SKIP reason"
-- instead and exits 0.  Under `ehalab run` it does nothing.
function M.nothing_to_test(reason)
  if type(reason) ~= "string" or reason == "" then
    error("test.nothing_to_test(reason): say why there is nothing to test (a string)", 2)
  end
  core._nothing_to_test(reason)
end

-- test.procedure(name, fn): register a procedure; fn(t) gets the checks above
function M.procedure(name, fn)
  if type(name) ~= "string" or type(fn) ~= "function" then
    error("test.procedure(name, function(t) ... end)", 2)
  end
  procedures[#procedures + 1] = { name = name, fn = fn }
end

-- run every registered procedure not run yet; returns checks, failed, errors
function M._run_registered()
  local checks, failed, errors = 0, 0, 0
  while #procedures > 0 do
    local p = table.remove(procedures, 1)
    local self = setmetatable({ name = p.name, checks = 0, failed = 0 }, Proc)
    local ok, err = xpcall(p.fn, core._traceback, self)
    checks, failed = checks + self.checks, failed + self.failed
    if not ok then
      errors = errors + 1
      core._error(p.name, tostring(err))
    end
  end
  return checks, failed, errors
end

return M
