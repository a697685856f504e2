-- unknown_unit.lua -- an unknown unit is named, with the parameter
-- expect: exit 2
-- stderr: "area" "unknown unit 'furlongs'"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 furlongs^2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
