-- nul_units_si_reference.lua -- eha.units.si with a NUL in the reference unit
-- expect: exit 2
-- stderr: "NUL" "reference unit"
local eha = require "ehalab"
print(eha.units.si("1 m", "m\0kg"))
