-- int_pole_pairs_fraction.lua -- 3.5 pole pairs
-- expect: exit 2
-- stderr: "pole_pairs" "integer"
local eha = require "ehalab"
local m = eha.motor.pmsm { pole_pairs = 3.5 }
