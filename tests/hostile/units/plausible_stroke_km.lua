-- plausible_stroke_km.lua -- a stroke of 1 km
-- expect: exit 0
-- stderr: "warning" "stroke" "plausible"
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm2", stroke = "1 km", line_volume = "1e-3 m3" }
