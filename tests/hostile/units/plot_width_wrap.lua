-- plot_width_wrap.lua -- width = 2^32 + 640 must not become 640 (issue 12)
-- expect: exit 2
-- args: --plot-dump
-- stderr: "width"
-- nostdout: "set terminal"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
print(r:plot { "x", output = "p.txt", width = 2^32 + 640 })
