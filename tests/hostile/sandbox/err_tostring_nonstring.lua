-- err_tostring_nonstring.lua -- __tostring returning a number is not taken as the message
-- expect: exit 2
-- stderr: "err_tostring_nonstring.lua:4: (error object is a table value)"
error(setmetatable({}, { __tostring = function() return 42 end }))
