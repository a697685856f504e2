-- to_bad_unit.lua -- units.to(1, "1e400 m"): the unit text is refused with a message
-- expect: exit 2
-- stderr: "units.to"
local eha = require "ehalab"
print(eha.units.to(1, "1e400 m"))
