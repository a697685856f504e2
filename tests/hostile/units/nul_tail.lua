-- nul_tail.lua -- a NUL after a valid area: C would read "0.002 m2" only (issue 12)
-- expect: exit 2
-- stderr: "area" "NUL"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "0.002 m2\0junk", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
