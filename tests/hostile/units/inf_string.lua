-- inf_string.lua -- "-inf m" as a position
-- expect: exit 2
-- stderr: "finite"
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm2", stroke = "0.1 m", x_min = "-inf m", line_volume = "1e-3 m3" }
