-- category_nul.lua -- a category name with a NUL: refused
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result raised"
-- stdout: "NUL"
-- nostdout: "set terminal"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.txt", panels = { { categories = { "a\0b", "c" }, series = { { y = { 1, 2 }, style = "bars" } } } } })
