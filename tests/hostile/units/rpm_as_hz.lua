-- rpm_as_hz.lua -- units.si("60 rpm", "Hz") is 1 Hz (or refused), never 6.28: an angular rate read in rad/s where cycles per second were asked
-- expect: exit 2
-- nostdout: "value 6.28"
-- stderr: "2 pi apart"
local eha = require "ehalab"
local v = eha.units.si("60 rpm", "Hz")
print("value", v)
