-- err_tostring_raises.lua -- a __tostring that raises: still an error exit with a message
-- expect: exit 2
-- stderr: "ehalab:"
error(setmetatable({}, { __tostring = function() error("inner") end }))
