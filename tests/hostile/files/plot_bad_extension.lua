-- plot_bad_extension.lua -- an output name gnuplot has no terminal for
-- expect: exit 0
-- stdout: "nil" "p.exe" "unknown file type"
-- absent: out/p.exe
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print(r:plot { "x", output = "p.exe" })
