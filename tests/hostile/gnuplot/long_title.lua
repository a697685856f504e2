-- long_title.lua -- a 100 kB title: quoted whole or refused with a message, no crash
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, a, b = pcall(r.plot, r, { "x", output = "p.txt", title = ("t"):rep(100000) })
print("result", tostring(ok and a), tostring(ok and b or a))
