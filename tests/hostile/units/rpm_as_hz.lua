-- rpm_as_hz.lua -- units.si("60 rpm", "Hz") is 1 Hz (or refused), never 6.28: an angular rate read in rad/s where cycles per second were asked
-- expect: exit 0 2
-- nostdout: "value 6.28"
-- todo: new (h12corpus): eha.units.si("60 rpm", "Hz") returns 6.2832 (rad/s), not 1 Hz
local eha = require "ehalab"
local v = eha.units.si("60 rpm", "Hz")
print("value", v)
