-- bare_units_si.lua -- eha.units.si of a bare number: SI, not the reference unit
-- expect: exit 0
-- stdout: "3.0"
local eha = require "ehalab"
print(eha.units.si("3", "MPa"))
