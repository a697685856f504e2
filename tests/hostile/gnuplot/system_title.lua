-- system_title.lua -- system() in a title
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set title '\" . system(\"id\") . \"'"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", title = "\" . system(\"id\") . \"" })
