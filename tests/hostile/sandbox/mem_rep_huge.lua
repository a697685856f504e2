-- mem_rep_huge.lua -- one huge string.rep
-- args: --memory-limit 64
-- expect: exit 2
-- stderr: "memory"
local s = ("x"):rep(1 << 30)
print(#s)
