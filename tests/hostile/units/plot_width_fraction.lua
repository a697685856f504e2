-- plot_width_fraction.lua -- width = 640.5 is not a pixel count
-- expect: exit 2
-- args: --plot-dump
-- stderr: "width"
-- nostdout: "set terminal"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
print(r:plot { "x", output = "p.txt", width = 640.5 })
