-- dollar_title.lua -- $(...) in a title (CVE-2018-7440 was missed by a bad-character list)
-- expect: exit 0
-- args: --plot-dump
-- stdout: "set title '$(id)'"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", title = "$(id)" })
