-- gc_resurrect_chain.lua -- finalizers that make new finalized objects: ends (Lua does not mark objects made at close)
-- args: --time-limit 5
-- expect: exit 0 2
-- stdout: "end"
-- time: 20
local function mk() return setmetatable({}, { __gc = function() keep = mk() end }) end
keep = mk()
for i = 1, 10 do collectgarbage() end
print("end")
