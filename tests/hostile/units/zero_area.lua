-- zero_area.lua -- a zero area is out of range
-- expect: exit 2
-- stderr: "area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = 0, stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
