-- subnormal_string.lua -- "5e-324 kg": subnormal in SI
-- expect: exit 2
-- stderr: "subnormal" "mass"
local eha = require "ehalab"
local l = eha.load { mass = "5e-324 kg" }
