-- csv_read_ragged.lua -- a row with fewer fields names the line
-- expect: exit 0
-- stdout: "result false" "d.csv:3"
-- present: d.csv
-- setup: printf 't,x\n0,1\n1\n' > d.csv
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
