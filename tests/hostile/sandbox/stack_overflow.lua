-- stack_overflow.lua -- unbounded recursion: Lua's stack overflow, exit 2
-- expect: exit 2
-- stderr: "stack overflow"
local function f() return 1 + f() end
f()
