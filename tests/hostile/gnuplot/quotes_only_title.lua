-- quotes_only_title.lua -- a title of quotes only
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set title ''''''''"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", title = "'''" })
