-- subnormal_units_parse.lua -- eha.units.parse of a subnormal
-- expect: exit 2
-- stderr: "subnormal"
local eha = require "ehalab"
print(eha.units.parse("4e-320"))
