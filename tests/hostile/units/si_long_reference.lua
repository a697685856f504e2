-- si_long_reference.lua -- units.si with a 200-character reference unit: an error, not a wrong value from a cut buffer
-- expect: exit 2
-- stderr: "units.si"
local eha = require "ehalab"
print(eha.units.si("5 m", ("m"):rep(200)))
