-- nul_number_tail.lua -- a NUL between the number and its unit: C would read a bare 0.1
-- expect: exit 2
-- stderr: "NUL" "stroke"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm2", stroke = "0.1\0 mm", line_volume = "1e-3 m3" }
print("built")
