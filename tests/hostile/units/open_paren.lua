-- open_paren.lua -- an unbalanced parenthesis
-- expect: exit 2
-- stderr: "area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1 m^5/(N*s", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
