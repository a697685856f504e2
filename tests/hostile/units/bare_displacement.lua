-- bare_displacement.lua -- a bare displacement is SI (m^3/rad), like a Lua number
-- expect: exit 0
-- stdout: "1.5e-06"
local eha = require "ehalab"
local p = eha.pump.linear { displacement = "1.5e-6" }
print(p.displacement)
