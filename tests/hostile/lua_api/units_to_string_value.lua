-- units_to_string_value.lua -- eha.units.to("5", "mm")
-- expect: exit 2
-- stderr: "units.to" "number in SI"
local eha = require "ehalab"
print(eha.units.to("5", "mm"))
