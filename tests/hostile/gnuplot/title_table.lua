-- title_table.lua -- a title that is a table: refused with its type (was silently no title)
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result raised"
-- stdout: "expected a string, got a table"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { title = {}, output = "p.txt", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
