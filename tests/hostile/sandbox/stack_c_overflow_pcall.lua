-- stack_c_overflow_pcall.lua -- nested pcalls to C-stack depth: an error, not a crash
-- expect: exit 0 2
-- stdout: "done"
local function f() pcall(f) end
f()
print("done")
