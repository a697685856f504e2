-- nan_number.lua -- a NaN number (0/0) for an area
-- expect: exit 2
-- stderr: "area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = 0/0, stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
