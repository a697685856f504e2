-- case_typo.lua -- "23.72 CM2": the nearest unit is suggested
-- expect: exit 2
-- stderr: "area" "cm"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 CM2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
