-- plot_scale_zero.lua -- scale = 0 is refused (documented: finite, not 0)
-- expect: exit 2
-- args: --plot-dump
-- stderr: "scale"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
print(r:plot { "x", output = "p.txt", scale = 0 })
