-- comma_decimal.lua -- a decimal comma: "23,7 cm2"
-- expect: exit 2
-- stderr: "area"
local eha = require "ehalab"
local c = eha.cylinder { area = "23,7 cm2", stroke = "0.1 m", line_volume = "1e-3 m3" }
