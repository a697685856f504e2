-- plot_scale_subnormal.lua -- scale = 1e-320
-- expect: exit 2
-- stderr: "scale"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "p.png", scale = 1e-320 }
