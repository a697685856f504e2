-- backslash_title.lua -- backslashes are not escapes inside single quotes
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set title 'a\\nb\\'"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", title = "a\\nb\\" })
