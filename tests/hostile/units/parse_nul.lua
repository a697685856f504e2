-- parse_nul.lua -- units.parse("28 MPa\0kg"): NUL refused (issue 12)
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
print(eha.units.parse("28 MPa\0kg"))
