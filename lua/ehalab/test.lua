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
-- measured value is shown
local function limit_of(x, what)
  if type(x) == "number" then return x, nil end
  if type(x) ~= "string" then
    error(string.format("%s: a limit must be a number (SI) or a string with units, got a %s", what, type(x)), 4)
  end
  local ok, v = pcall(units.parse, x)
  if not ok then error(string.format("%s: limit %q: %s", what, x, v), 4) end
  local unit = x:match("^%s*[-+]?[%d%.]+[eE]?[-+]?%d*%s*(.-)%s*$")
  return v, unit ~= "" and unit or nil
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

-- t:max(id, what, value, limit): value <= limit
function Proc:max(id, what, value, limit)
  local l, unit = limit_of(limit, id)
  local ok = is_number(value) and value <= l
  return record(self, id, what, ok, show(value, unit), "<= " .. show(l, unit))
end

-- t:min(id, what, value, limit): value >= limit
function Proc:min(id, what, value, limit)
  local l, unit = limit_of(limit, id)
  local ok = is_number(value) and value >= l
  return record(self, id, what, ok, show(value, unit), ">= " .. show(l, unit))
end

-- t:within(id, what, value, lo, hi): lo <= value <= hi
function Proc:within(id, what, value, lo, hi)
  local a, unit = limit_of(lo, id)
  local b, unit2 = limit_of(hi, id)
  unit = unit or unit2
  if a > b then error(string.format("%s: band [%s, %s] is empty", id, show(a, unit), show(b, unit)), 2) end
  local ok = is_number(value) and value >= a and value <= b
  return record(self, id, what, ok, show(value, unit), string.format("in [%s, %s]", show(a, unit), show(b, unit)))
end

-- t:near(id, what, value, target, tolerance): |value - target| <= tolerance
function Proc:near(id, what, value, target, tol)
  local c, unit = limit_of(target, id)
  local d, unit2 = limit_of(tol, id)
  unit = unit or unit2
  local ok = is_number(value) and math.abs(value - c) <= d
  return record(self, id, what, ok, show(value, unit), string.format("%s +- %s", show(c, unit), show(d, unit)))
end

-- t:truth(id, what, condition [, detail]): a yes/no requirement
function Proc:truth(id, what, cond, detail)
  return record(self, id, what, cond and true or false, cond and "yes" or "no", "yes", detail)
end

-- t:note(...): a line in the report (a TAP comment under `ehalab test`)
function Proc:note(...)
  print(...)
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
