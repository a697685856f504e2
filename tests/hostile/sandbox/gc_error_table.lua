-- gc_error_table.lua -- a finalizer raising a table: still reported
-- expect: exit 2
-- stderr: "error in __gc"
setmetatable({}, { __gc = function() error({}) end })
collectgarbage()
