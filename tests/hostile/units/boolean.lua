-- boolean.lua -- a boolean for an area
-- expect: exit 2
-- stderr: "area" "boolean"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = true, stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
