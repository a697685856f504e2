-- coroutine_loop.lua -- a busy loop inside a coroutine stops at the time limit
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- time: 10
local eha = require "ehalab"
coroutine.wrap(function() while true do end end)()
