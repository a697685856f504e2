-- busy_loop_pcall_exit0.lua -- pcall swallowing the limit and then ending normally still exits non-zero
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- nostdout: "escaped"
-- time: 10
local eha = require "ehalab"
pcall(function() while true do end end)
print("escaped")
