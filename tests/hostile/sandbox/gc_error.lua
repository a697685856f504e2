-- gc_error.lua -- an error in a finalizer fails the run (Lua only warns)
-- expect: exit 2
-- stderr: "error in __gc" "boom"
-- stdout: "after"
setmetatable({}, { __gc = function() error("boom") end })
collectgarbage()
print("after")
