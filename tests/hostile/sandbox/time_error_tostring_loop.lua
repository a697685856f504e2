-- time_error_tostring_loop.lua -- an error object whose __tostring loops is stopped (the handler is Lua)
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
error(setmetatable({}, { __tostring = function() while true do end end }))
