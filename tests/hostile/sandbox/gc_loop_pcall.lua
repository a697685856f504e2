-- gc_loop_pcall.lua -- a looping finalizer cannot be caught by pcall
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- nostdout: "escaped"
-- time: 30
local eha = require "ehalab"
setmetatable({}, { __gc = function() while true do end end })
print(pcall(collectgarbage))
print("escaped")
