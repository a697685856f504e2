-- logx_nonpositive.lua -- logx with x = 0: nil and a message naming the point
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result nil"
-- nostdout: "set terminal"
local eha = require "ehalab"
print("result", eha.plot { output = "p.txt", logx = true, panels = { { series = { { x = { 0, 1 }, y = { 1, 2 } } } } } })
