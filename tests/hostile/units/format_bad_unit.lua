-- format_bad_unit.lua -- eha.format(1, "furlong"): an unknown unit is named
-- expect: exit 2
-- stderr: "furlong"
local eha = require "ehalab"
print(eha.format(1, "furlong"))
