-- int_pole_pairs_wrap.lua -- 2^32 + 4 pole pairs must not become 4
-- expect: exit 2
-- stderr: "pole_pairs" "out of range"
local eha = require "ehalab"
local m = eha.motor.pmsm { pole_pairs = 2^32 + 4 }
