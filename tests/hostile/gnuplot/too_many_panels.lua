-- too_many_panels.lua -- 7 panels (at most 6)
-- expect: exit 2
-- args: --plot-dump
-- stderr: "panel"
-- nostdout: "set terminal"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local p = {}
for i = 1, 7 do p[i] = { "x" } end
print(r:plot { panels = p, output = "p.txt" })
