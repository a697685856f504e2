-- value_overflow.lua -- a value that overflows when scaled to SI
-- expect: exit 2
-- stderr: "area" "range"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1e308 km^2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
