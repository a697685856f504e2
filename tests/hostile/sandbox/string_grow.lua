-- string_grow.lua -- strings concatenated without end stop at --memory-limit
-- expect: exit 2
-- args: --memory-limit 50
-- stderr: "memory"
-- time: 20
local eha = require "ehalab"
local s = "x"
while true do s = s .. s end
