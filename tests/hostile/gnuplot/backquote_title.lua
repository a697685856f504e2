-- backquote_title.lua -- backquotes in a title are shown, never run (gnuplot substitutes `...` outside single quotes)
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set title 'a`touch pwned`b'"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", title = "a`touch pwned`b" })
