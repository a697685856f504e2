-- nul_in_unit.lua -- an embedded NUL in a unit string: C sees "28 MPa", the rest is silently lost
-- expect: exit 2
-- stderr: "NUL" "bulk_modulus"
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = "28 MPa\0junk kg" }
print(f)
