-- string_find_backtrack.lua -- a backtracking pattern in string.find (C work) stops at the time limit (issue 12)
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- time: 30
local eha = require "ehalab"
print(string.find(("a"):rep(60), ("a-"):rep(12) .. "b"))
