-- no_number.lua -- a unit without a number
-- expect: exit 2
-- stderr: "area" "number"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = " cm2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
