-- csv_read_wide.lua -- 100000 columns: refused with the limit
-- expect: exit 0
-- skip: python3
-- stdout: "result false" "columns"
-- present: d.csv
-- setup: python3 -c "open('d.csv','w').write(','.join('c%d'%i for i in range(100000))+chr(10))"
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
