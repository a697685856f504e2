-- title_nul_eha_plot.lua -- eha.plot with a NUL in its title: refused, not cut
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
try(eha.plot, { title = "ok\0'; system('id')", output = "p.txt", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
