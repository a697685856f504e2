-- stack_overflow.lua -- unbounded recursion ends with a message, exit 2
-- expect: exit 2
-- stderr: "stack overflow"
local eha = require "ehalab"
local function f(n) return 1 + f(n + 1) end
f(1)
