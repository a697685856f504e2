-- invalid_utf8_title.lua -- invalid UTF-8 in a title (gnuplot is told utf8)
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, a, b = pcall(r.plot, r, { "x", output = "p.txt", title = "caf\233" })
print("result", tostring(ok and a), tostring(ok and b or a))
