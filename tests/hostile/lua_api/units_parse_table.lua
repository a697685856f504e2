-- units_parse_table.lua -- eha.units.parse({})
-- expect: exit 2
-- stderr: "units.parse" "expected a string"
local eha = require "ehalab"
print(eha.units.parse({}))
