-- read_csv_fifo.lua -- read_csv of a FIFO is refused, not blocked on
-- expect: exit 0
-- args: --time-limit 5
-- stdout: "result false" "regular file"
-- setup: mkfifo f.csv
local eha = require "ehalab"
local ok, e = pcall(eha.read_csv, "f.csv")
print("result", ok, e)
