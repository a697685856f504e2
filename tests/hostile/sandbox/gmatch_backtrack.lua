-- gmatch_backtrack.lua -- a backtracking pattern in string.gmatch stops at the time limit
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- time: 30
local eha = require "ehalab"
for m in ("a"):rep(60):gmatch(("a-"):rep(12) .. "b") do print(m) end
