-- error_tostring_raises.lua -- an error object whose __tostring itself raises: still a message, exit 2, no crash
-- expect: exit 2
-- stderr: "error"
local eha = require "ehalab"
local e = setmetatable({}, { __tostring = function() error("inner") end })
error(e)
