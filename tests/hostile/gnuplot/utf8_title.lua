-- utf8_title.lua -- UTF-8 in a title is kept
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set title 'ω_n = 2πf'"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", title = "\u{3c9}_n = 2\u{3c0}f" })
