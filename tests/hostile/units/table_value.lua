-- table_value.lua -- a table for an area
-- expect: exit 2
-- stderr: "area" "table"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = {}, stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
