-- nul_rplot_output.lua -- r:plot output with a NUL: refused before gnuplot
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result raised"
-- stdout: "NUL byte"
-- nostdout: "set terminal"
local eha = require "ehalab"
local act = require "act" ()
local r = assert(act:step { to = "1 mm", duration = "0.02 s" })
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(r.plot, r, { "x", output = "p.png\0" })
