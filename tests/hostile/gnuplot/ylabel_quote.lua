-- ylabel_quote.lua -- a quote and a semicolon in the y label
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set ylabel '''; system(''id''); '''"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", ylabel = "'; system('id'); '" })
