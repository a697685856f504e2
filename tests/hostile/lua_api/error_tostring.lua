-- error_tostring.lua -- an error object with __tostring: its text and the location (issue 12)
-- expect: exit 2
-- stderr: "custom failure" "ehalab: error_tostring.lua:6:"
local eha = require "ehalab"
local e = setmetatable({}, { __tostring = function() return "custom failure" end })
error(e)
