-- plot_ylabel_table.lua -- ylabel = {}
-- expect: exit 2
-- stderr: "plot: 'ylabel'"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "p.png", ylabel = {} }
