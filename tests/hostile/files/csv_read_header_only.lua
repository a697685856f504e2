-- csv_read_header_only.lua -- a header and no rows: empty columns
-- expect: exit 0
-- stdout: "result true 0"
-- present: d.csv
-- setup: printf 't,x\n' > d.csv
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
