-- plot_unknown_option.lua -- an unknown plot option names the nearest one
-- expect: exit 2
-- args: --plot-dump
-- stderr: "titel" "title"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print(r:plot { "x", output = "p.txt", titel = "t" })
