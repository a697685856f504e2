-- plot_scale_zero.lua -- scale = 0
-- expect: exit 2
-- stderr: "scale"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "p.png", scale = 0 }
