-- csv_read_many_rows.lua -- 500000 rows read within the limits
-- expect: exit 0
-- skip: python3
-- stdout: "result true 500000 0.0 1.0"
-- present: d.csv
-- setup: python3 -c "open('d.csv','w').write('t,x'+chr(10)+''.join('%d,%d'%(i,i)+chr(10) for i in range(500000)))"
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
