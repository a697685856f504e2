-- csv_newline_name.lua -- r:write_csv to a name with a newline
-- expect: exit 0 2
-- nostdout: "result true"
-- absent: out/a
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, e = r:write_csv("a\nb.csv")
print("result", ok, e)
