-- mem_coroutines.lua -- many coroutines
-- args: --memory-limit 64
-- expect: exit 2
-- stderr: "memory limit of 64 MiB exceeded"
local t = {}
for i = 1, math.huge do t[i] = coroutine.create(function() end) end
