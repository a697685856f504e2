-- long_units_to.lua -- units.to with a 300-byte unit
-- expect: exit 2
-- stderr: "units.to" "too long"
local eha = require "ehalab"
print(eha.units.to(1, ("m"):rep(300)))
