-- int_plot_width_string.lua -- a plot width given as a string
-- expect: exit 2
-- stderr: "width" "whole number"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "w.png", width = "640" }
