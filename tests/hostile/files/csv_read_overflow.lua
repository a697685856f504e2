-- csv_read_overflow.lua -- a cell of 1e999 overflows a double: refused, not read as inf
-- expect: exit 0
-- stdout: "result false" "beyond the range of a double"
-- nostdout: "result true"
-- present: d.csv
-- setup: printf 't,x\n0,1e999\n' > d.csv
-- (a defect found by the corpus, fixed)
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
