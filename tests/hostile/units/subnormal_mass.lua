-- subnormal_mass.lua -- a mass of 1e-320 kg: a subnormal double, no physical value
-- expect: exit 2
-- stderr: "subnormal" "mass"
-- nostdout: "built"
local eha = require "ehalab"
local l = eha.load { mass = 1e-320 }
print("built")
