-- xy_length_mismatch.lua -- x and y of different lengths
-- expect: exit 2
-- args: --plot-dump
-- stderr: "y"
-- nostdout: "set terminal"
local eha = require "ehalab"
print(eha.plot { output = "p.txt", panels = { { series = { { x = { 1, 2, 3 }, y = { 1, 2 } } } } } })
