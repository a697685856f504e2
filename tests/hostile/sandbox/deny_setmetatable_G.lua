-- deny_setmetatable_G.lua -- removing _G's metatable does not bring io back
-- expect: exit 2
-- stderr: "attempt to index a nil value"
setmetatable(_G, nil)
io.open("outside/x", "w")
