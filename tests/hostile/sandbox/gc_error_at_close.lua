-- gc_error_at_close.lua -- an error in a finalizer run by lua_close fails the run
-- expect: exit 2
-- stderr: "error in __gc"
keep = setmetatable({}, { __gc = function() error("late") end })
