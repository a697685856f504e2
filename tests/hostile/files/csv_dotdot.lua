-- csv_dotdot.lua -- r:write_csv to ../r.csv is refused
-- expect: exit 0 2
-- nostdout: "result true"
-- absent: r.csv
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, e = r:write_csv("../r.csv")
print("result", ok, e)
