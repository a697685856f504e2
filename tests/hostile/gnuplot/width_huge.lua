-- width_huge.lua -- width = 1e6 is past the documented 10000
-- expect: exit 2
-- args: --plot-dump
-- stderr: "width"
-- nostdout: "set terminal"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print(r:plot { "x", output = "p.txt", width = 1e6 })
