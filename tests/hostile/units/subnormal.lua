-- subnormal.lua -- area = 5e-324: an underflow, not a physical value (issue 12)
-- expect: exit 2
-- stderr: "area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = 5e-324, stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
