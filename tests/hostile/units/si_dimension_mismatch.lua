-- si_dimension_mismatch.lua -- units.si("28 MPa", "m") names both dimensions
-- expect: exit 2
-- stderr: "pressure" "length"
local eha = require "ehalab"
print(eha.units.si("28 MPa", "m"))
