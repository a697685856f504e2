-- plot_scale_table.lua -- scale = {}
-- expect: exit 2
-- stderr: "plot: 'scale'"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "p.png", scale = {} }
