-- plot_scale_unit.lua -- scale = "1000 mm" (was: bad argument #-1 to '?')
-- expect: exit 2
-- stderr: "plot: 'scale'" "'1000 mm'"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "p.png", scale = "1000 mm" }
