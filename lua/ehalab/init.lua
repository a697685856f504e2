-- ehalab: the Lua API.  The components, the actuator builder, signals and
-- units come from the C core; this file adds the pure-Lua helpers.
-- See ehalab-lua(7).
local core = require "ehalab.core"

local M = {}
for k, v in pairs(core) do
  if k:sub(1, 1) ~= "_" then M[k] = v end
end

M.test = require "ehalab.test"

-- mission(act, spec): efficiency and losses over a mission profile (ehalab/study.lua)
M.mission = require("ehalab.study").mission
-- design{...}: requirements to rated components and an actuator (ehalab/design.lua)
M.design = require("ehalab.design").design
M.surface_requirements = require("ehalab.design").surface_requirements
M.design_trade = require("ehalab.design").trade

-- format(value, unit [, digits]): an SI value written in a unit, "12.35 mm"
function M.format(value, unit, digits)
  if digits ~= nil and not (math.type(digits) == "integer" or (type(digits) == "number" and digits == math.floor(digits)))
     or digits ~= nil and not (digits >= 1 and digits <= 17) then
    error(string.format("format: digits = %s must be a whole number from 1 to 17 (significant digits)", tostring(digits)), 2)
  end
  if value == nil then return "n/a" end
  if value ~= value then return "n/a" end
  local v = unit and unit ~= "" and core.units.to(value, unit) or value
  return string.format("%." .. math.tointeger(digits or 4) .. "g%s%s", v, unit and unit ~= "" and " " or "", unit or "")
end

-- text_table{ header = {...}, rows = {{...}, ...} }: aligned columns for reports
function M.text_table(t)
  if type(t) ~= "table" or type(t.header) ~= "table" or type(t.rows) ~= "table" then
    error("text_table: expects { header = { ... }, rows = { { ... }, ... } }, got " ..
          (type(t) ~= "table" and "a " .. type(t) or type(t.header) ~= "table" and "no header list" or "no rows list"), 2)
  end
  for i, row in ipairs(t.rows) do
    if type(row) ~= "table" then error(string.format("text_table: row %d is a %s, not a list of cells", i, type(row)), 2) end
  end
  local widths, lines = {}, {}
  local function measure(row)
    for i, cell in ipairs(row) do
      local n = utf8.len(tostring(cell)) or #tostring(cell)
      if n > (widths[i] or 0) then widths[i] = n end
    end
  end
  measure(t.header)
  for _, row in ipairs(t.rows) do measure(row) end
  local function line(row)
    local out = {}
    for i, cell in ipairs(row) do
      local s = tostring(cell)
      local pad = widths[i] - (utf8.len(s) or #s)
      out[i] = i == 1 and s .. string.rep(" ", pad) or string.rep(" ", pad) .. s
    end
    return table.concat(out, "  ")
  end
  lines[1] = line(t.header)
  local rule = {}
  for i = 1, #widths do rule[i] = string.rep("-", widths[i]) end
  lines[2] = table.concat(rule, "  ")
  for _, row in ipairs(t.rows) do lines[#lines + 1] = line(row) end
  return table.concat(lines, "\n")
end

-- ledger_table(r): the energy of every power term of a result, by kind
function M.ledger_table(r)
  if type(r) ~= "userdata" and type(r) ~= "table" or not pcall(function() return r.balance.input, r.ledger end) then
    error("ledger_table: expects a run's result (act:step or act:run), got " .. (r == nil and "nil" or "a " .. type(r)), 2)
  end
  local rows, input = {}, r.balance.input
  for _, term in ipairs(r.ledger) do
    rows[#rows + 1] = { term.name, term.kind, string.format("%.3f", term.energy),
                        input ~= 0 and string.format("%.2f", 100 * term.energy / input) or "" }
  end
  local b = r.balance
  rows[#rows + 1] = { "residual", "balance", string.format("%.3g", b.residual),
                      string.format("%.2g", 100 * b.relative) }
  return M.text_table{ header = { "term", "kind", "energy [J]", "% of input" }, rows = rows }
end

-- eha.<unknown>: an error that names it and suggests the nearest known name
-- (a typo such as eha.cylindr{...} was "attempt to call a nil value")
local function distance(a, b)
  local prev = {}
  for j = 0, #b do prev[j] = j end
  for i = 1, #a do
    local cur = { [0] = i }
    for j = 1, #b do
      cur[j] = math.min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a:byte(i) == b:byte(j) and 0 or 1))
    end
    prev = cur
  end
  return prev[#b]
end

setmetatable(M, { __index = function(_, key)
  if type(key) ~= "string" then return nil end
  local best, bestd = nil, math.huge
  for name in pairs(M) do
    local d = distance(key, name)
    if d < bestd then best, bestd = name, d end
  end
  if best and bestd <= (#key < 6 and 2 or #key // 3 + 1) then
    error(string.format("ehalab has no '%s' (did you mean '%s'?)", key, best), 2)
  end
  error(string.format("ehalab has no '%s' (see ehalab-lua(7))", key), 2)
end })

return M
