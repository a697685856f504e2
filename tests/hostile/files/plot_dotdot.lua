-- plot_dotdot.lua -- r:plot output "../p.svg" is refused
-- expect: exit 0 2
-- nostdout: "result true"
-- absent: p.svg
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, e = r:plot { "x", output = "../p.svg" }
print("result", ok, e)
