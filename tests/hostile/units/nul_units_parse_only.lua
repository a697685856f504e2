-- nul_units_parse_only.lua -- a NUL as the whole unit
-- expect: exit 2
-- stderr: "NUL" "units.parse"
local eha = require "ehalab"
print(eha.units.parse("5\0"))
