-- height_nan.lua -- height = 0/0
-- expect: exit 2
-- args: --plot-dump
-- stderr: "height"
-- nostdout: "set terminal"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print(r:plot { "x", output = "p.txt", height = 0/0 })
