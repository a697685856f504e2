-- gsub_backtrack.lua -- a backtracking pattern in string.gsub stops at the time limit
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- time: 30
local eha = require "ehalab"
print(("a"):rep(60):gsub(("a-"):rep(12) .. "b", "x"))
