-- csv_read_nul.lua -- a NUL byte: not a text file
-- expect: exit 0
-- stdout: "result false" "NUL"
-- present: d.csv
-- setup: printf 't,x\n0,1\000junk\n' > d.csv
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
