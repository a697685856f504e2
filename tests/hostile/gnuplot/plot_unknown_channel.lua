-- plot_unknown_channel.lua -- an unknown channel in r:plot
-- expect: exit 2
-- args: --plot-dump
-- stderr: "nope"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print(r:plot { "nope", output = "p.txt" })
