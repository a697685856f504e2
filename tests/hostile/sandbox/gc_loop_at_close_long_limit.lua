-- gc_loop_at_close_long_limit.lua -- at close the finalizers get a short budget even under a long --time-limit
-- args: --time-limit 600
-- expect: exit 2
-- stderr: "a __gc finalizer at the end of the script"
-- time: 15
keep = setmetatable({}, { __gc = function() while true do end end })
