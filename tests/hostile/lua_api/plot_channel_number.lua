-- plot_channel_number.lua -- a plot channel given by number
-- expect: exit 2
-- stderr: "channel"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { 5, output = "p.png" }
