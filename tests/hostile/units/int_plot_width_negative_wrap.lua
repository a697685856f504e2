-- int_plot_width_negative_wrap.lua -- a width of -2^32 + 640
-- expect: exit 2
-- stderr: "width"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "w.png", width = -2^32 + 640 }
