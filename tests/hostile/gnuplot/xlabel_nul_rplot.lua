-- xlabel_nul_rplot.lua -- r:plot with a NUL in xlabel: refused
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result raised"
-- stdout: "NUL"
-- nostdout: "set terminal"
local eha = require "ehalab"
local act = require "act" ()
local r = assert(act:step { to = "1 mm", duration = "0.02 s" })
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(r.plot, r, { "x", output = "p.txt", xlabel = "t\0x" })
