-- csv_read_empty.lua -- an empty CSV file: no header, said so
-- expect: exit 0
-- stdout: "result false" "no header"
-- present: d.csv
-- setup: printf '' > d.csv
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
