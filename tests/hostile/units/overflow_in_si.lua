-- overflow_in_si.lua -- 1e308 kN overflows to inf in SI
-- expect: exit 2
-- stderr: "out of range" "force"
local eha = require "ehalab"
local l = eha.load { mass = 1, force = "1e308 kN" }
