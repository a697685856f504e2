-- subnormal_after_scaling.lua -- 1e-305 um is 1e-311 m: subnormal only once in SI
-- expect: exit 2
-- stderr: "subnormal" "stroke"
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm2", stroke = "1e-305 um", line_volume = "1e-3 m3" }
