-- gc_loop_exit.lua -- a __gc finalizer that loops at exit stops at the time limit (issue 12)
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "__gc" "time-limit"
-- time: 30
local eha = require "ehalab"
setmetatable({}, { __gc = function() while true do end end })
print("end of chunk")
