-- busy_loop_pcall.lua -- a loop that catches the time-limit error with pcall is still stopped
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- time: 10
local eha = require "ehalab"
while true do pcall(function() while true do end end) end
