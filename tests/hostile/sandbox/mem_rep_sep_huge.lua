-- mem_rep_sep_huge.lua -- string.rep with a separator
-- args: --memory-limit 64
-- expect: exit 2
-- stderr: "memory"
local s = ("x"):rep(1 << 26, "yy")
print(#s)
