-- mem_concat_pcall.lua -- doubling a string inside pcall cannot swallow the memory stop
-- args: --memory-limit 64
-- expect: exit 2
-- stderr: "memory limit of 64 MiB exceeded"
-- nostdout: "escaped"
local s = "x"
for i = 1, 40 do pcall(function() s = s .. s end) end
print("escaped")
