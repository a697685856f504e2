-- csv_read_crlf.lua -- CRLF line ends read like LF
-- expect: exit 0
-- stdout: "result true 2 1.0 2.0"
-- present: d.csv
-- setup: printf 't,x\r\n0,1\r\n1,2\r\n' > d.csv
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
