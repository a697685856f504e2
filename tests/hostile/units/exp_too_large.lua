-- exp_too_large.lua -- an exponent past the limit
-- expect: exit 2
-- stderr: "area" "exponent"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1 m^999", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
