-- concat_huge.lua -- table.concat of a million long strings under a 50 MiB budget
-- expect: exit 2
-- args: --memory-limit 50
-- stderr: "memory"
-- time: 20
local eha = require "ehalab"
local t = {}
for i = 1, 1e6 do t[i] = ("y"):rep(100) .. i end
print(#table.concat(t))
