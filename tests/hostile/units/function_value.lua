-- function_value.lua -- a function for an area
-- expect: exit 2
-- stderr: "area" "function"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = print, stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
