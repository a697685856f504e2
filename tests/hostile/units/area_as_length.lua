-- area_as_length.lua -- a length for an area names both dimensions
-- expect: exit 2
-- stderr: "area" "length" "area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "5 mm", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
