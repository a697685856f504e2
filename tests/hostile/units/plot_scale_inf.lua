-- plot_scale_inf.lua -- scale = math.huge is refused
-- expect: exit 2
-- args: --plot-dump
-- stderr: "scale"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
print(r:plot { "x", output = "p.txt", scale = math.huge })
