-- too_many_series.lua -- 13 series in an eha.plot panel (at most 12)
-- expect: exit 2
-- args: --plot-dump
-- stderr: "series"
-- nostdout: "set terminal"
local eha = require "ehalab"
local s = {}
for i = 1, 13 do s[i] = { x = { 1, 2 }, y = { 1, 2 } } end
print(eha.plot { output = "p.txt", panels = { { series = s } } })
