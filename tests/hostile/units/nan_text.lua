-- nan_text.lua -- NaN written as text
-- expect: exit 2
-- stderr: "area" "finite"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "nan m2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
