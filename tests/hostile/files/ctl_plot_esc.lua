-- ctl_plot_esc.lua -- an ANSI escape in a plot's output name: refused
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result raised"
-- stdout: "control character (0x1b"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "\27[31mred.txt", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
