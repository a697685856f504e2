-- xlabel_backquote.lua -- backquotes in the x label
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set xlabel '`rm -rf /`'"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", xlabel = "`rm -rf /`" })
