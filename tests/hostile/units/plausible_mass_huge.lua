-- plausible_mass_huge.lua -- a 1e9 kg load
-- expect: exit 0
-- stderr: "warning" "mass" "plausible"
local eha = require "ehalab"
local l = eha.load { mass = 1e9 }
