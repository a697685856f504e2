-- exp_overflow_sum.lua -- exponents that add past signed char
-- expect: exit 2
-- stderr: "area" "exponent"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1 m^99 m^99 m^99", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
