-- scale_underflow_area.lua -- an area in um^2 um^2 ... that underflows to 0 m^2 must not be accepted as 0
-- expect: exit 2
-- stderr: "area"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1 " .. ("um^2 mm^-2 "):rep(60) .. "m2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
