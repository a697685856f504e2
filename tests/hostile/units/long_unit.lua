-- long_unit.lua -- a 20000-character unit symbol: no crash, a clear message
-- expect: exit 2
-- stderr: "area" "unit"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1 " .. ("x"):rep(20000), stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
