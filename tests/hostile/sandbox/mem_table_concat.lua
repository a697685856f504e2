-- mem_table_concat.lua -- table.concat of a huge result
-- args: --memory-limit 64
-- expect: exit 2
-- stderr: "memory"
local t = {}
for i = 1, 5e5 do t[i] = ("x"):rep(100) end
print(#table.concat(t, ("y"):rep(100)))
