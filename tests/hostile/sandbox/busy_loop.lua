-- busy_loop.lua -- while true do end stops at --time-limit
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- time: 10
local eha = require "ehalab"
while true do end
