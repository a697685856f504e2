-- int_plot_width_fraction.lua -- a plot width of 640.5 pixels
-- expect: exit 2
-- stderr: "width" "whole number"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "w.png", width = 640.5 }
