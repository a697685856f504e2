-- unit_squared_twice.lua -- "cm2 cm2" is m^4, not an area
-- expect: exit 2
-- stderr: "area" "expected an area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm2 cm2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
