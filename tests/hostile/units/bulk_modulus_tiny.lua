-- bulk_modulus_tiny.lua -- bulk_modulus = 1e-300: valid but absurd -- a plausibility warning (issue 12)
-- expect: exit 0 2
-- stderr: "bulk_modulus"
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = 1e-300 }
print("built")
