-- read_csv_dev_zero.lua -- read_csv of a link to /dev/zero is refused
-- expect: exit 0
-- args: --time-limit 5
-- stdout: "result false"
-- setup: ln -s /dev/zero z.csv
local eha = require "ehalab"
local ok, e = pcall(eha.read_csv, "z.csv")
print("result", ok, e)
