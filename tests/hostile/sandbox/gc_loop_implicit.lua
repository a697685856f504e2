-- gc_loop_implicit.lua -- a finalizer that loops, run by an ordinary allocation's collection step
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
-- time: 15
setmetatable({}, { __gc = function() while true do end end })
local t = {}
for i = 1, 1e7 do t[i % 1000] = { i } end
print("escaped")
