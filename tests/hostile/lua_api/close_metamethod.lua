-- close_metamethod.lua -- a to-be-closed variable whose __close raises at the end of the chunk
-- expect: exit 2
-- stderr: "close failed"
local eha = require "ehalab"
local x <close> = setmetatable({}, { __close = function() error("close failed") end })
print("body")
