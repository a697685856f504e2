-- nul_unit_middle.lua -- a NUL inside the unit symbol
-- expect: exit 2
-- stderr: "area" "NUL"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm\0" .. "2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
