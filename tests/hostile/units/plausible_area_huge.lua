-- plausible_area_huge.lua -- a 50 m^2 piston
-- expect: exit 0
-- stderr: "warning" "area"
local eha = require "ehalab"
local c = eha.cylinder { area = "50 m2", stroke = "0.1 m", line_volume = "1e-3 m3" }
