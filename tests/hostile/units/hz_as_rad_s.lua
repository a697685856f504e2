-- hz_as_rad_s.lua -- units.si("5 Hz", "rad/s") must not give 5: a frequency in Hz is 2 pi times that in rad/s (has_hz is ignored)
-- expect: exit 0 2
-- nostdout: "value 5.0"
local eha = require "ehalab"
local v = eha.units.si("5 Hz", "rad/s")
print("value", v)
