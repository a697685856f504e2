-- macro_title.lua -- an @macro in a title
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set title '@EHA_1'"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", title = "@EHA_1" })
