-- table_grow.lua -- a table that grows without end stops at --memory-limit
-- expect: exit 2
-- args: --memory-limit 50
-- stderr: "memory"
-- time: 20
local eha = require "ehalab"
local t = {}
for i = 1, 1e9 do t[i] = i end
