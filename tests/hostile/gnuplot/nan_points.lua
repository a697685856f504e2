-- nan_points.lua -- NaN and infinite points leave gaps, the stream stays numeric
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result" "plot $EHA"
-- nostdout: "nan" "inf"
local eha = require "ehalab"
print("result", eha.plot { output = "p.txt", panels = { { series = { { x = { 1, 2, 3 }, y = { 0/0, 1/0, 2 } } } } } })
