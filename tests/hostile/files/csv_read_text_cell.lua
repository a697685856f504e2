-- csv_read_text_cell.lua -- a cell that is no number names line and column
-- expect: exit 0
-- stdout: "result false" "d.csv:2" "'abc'"
-- present: d.csv
-- setup: printf 't,x\n0,abc\n' > d.csv
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
