-- index_cycle.lua -- an __index chain that loops on itself: Lua's own bound, an error not a hang
-- expect: exit 2
-- stderr: "'__index' chain too long; possible loop"
local t = {}
setmetatable(t, { __index = t })
print(t.x)
