-- nul_units_si_value.lua -- eha.units.si with a NUL in the value
-- expect: exit 2
-- stderr: "NUL" "units.si"
local eha = require "ehalab"
print(eha.units.si("1 m\0 km", "m"))
