-- gc_error.lua -- an error inside __gc is not swallowed with exit 0 (issue 12)
-- expect: exit 2
-- stderr: "finalizer failed"
local eha = require "ehalab"
setmetatable({}, { __gc = function() error("finalizer failed") end })
collectgarbage()
collectgarbage()
print("after")
