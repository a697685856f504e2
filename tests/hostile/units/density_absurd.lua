-- density_absurd.lua -- density 1.5e9 kg/m^3 (osmium is 2.2e4): a plausibility warning (issue 12)
-- expect: exit 0 2
-- stderr: "density"
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = "1.3e9 Pa", density = "1.5e9 kg/m^3" }
print("built")
