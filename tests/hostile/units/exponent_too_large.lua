-- exponent_too_large.lua -- m^100
-- expect: exit 2
-- stderr: "exponent too large"
local eha = require "ehalab"
print(eha.units.parse("1 m^100"))
