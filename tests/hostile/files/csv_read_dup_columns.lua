-- csv_read_dup_columns.lua -- two columns of the same name
-- expect: exit 0
-- stdout: "result false" "'x'"
-- present: d.csv
-- setup: printf 't,x,x\n0,1,2\n' > d.csv
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
