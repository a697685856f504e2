-- stroke_huge.lua -- stroke = 1e300: a warning or a refusal, never silence (issue 12)
-- expect: exit 0 2
-- stderr: "stroke"
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm2", stroke = 1e300, line_volume = "1e-3 m3" }
print("built")
