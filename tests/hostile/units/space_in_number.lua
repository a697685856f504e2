-- space_in_number.lua -- "1 e-3 m2": the exponent is not part of the number
-- expect: exit 2
-- stderr: "area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1 e-3 m2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
