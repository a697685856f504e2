-- nul_plot_output.lua -- eha.plot output with a NUL: refused before gnuplot
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result raised"
-- stdout: "NUL byte"
-- nostdout: "set terminal"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.txt\0.sh", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
