-- gc_loop_collect.lua -- a __gc finalizer that loops, run by collectgarbage(), stops at the time limit (issue 12)
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- nostdout: "after collect"
-- time: 30
local eha = require "ehalab"
setmetatable({}, { __gc = function() while true do end end })
collectgarbage()
print("after collect")
