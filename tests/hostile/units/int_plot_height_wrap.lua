-- int_plot_height_wrap.lua -- a plot height of 2^32 + 480 must not become 480
-- expect: exit 2
-- stderr: "height" "4294967776"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "h.png", height = 2^32 + 480 }
