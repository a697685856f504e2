-- plot_scale_units.lua -- scale = "1000 mm" gives a clear message, not "bad argument #-1 to '?'" (issue 12)
-- expect: exit 2
-- args: --plot-dump
-- stderr: "scale"
-- nostderr: "#-1" "'?'"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
print(r:plot { "x", output = "p.txt", scale = "1000 mm" })
