-- two_slashes.lua -- two slashes are ambiguous
-- expect: exit 2
-- stderr: "area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1 m2/s/s", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
