-- si_own_unit.lua -- a quantity converted to its own unit always works: units.si("1 Hz/rev", "Hz/rev") is its SI value, 1/(2 pi) 1/s (found by fuzz_units)
-- expect: exit 0
-- stdout: "value 0.1591549430919 3.0"
-- (a defect found by the fuzzer, fixed: it raised "a frequency in cycles per second")
local eha = require "ehalab"
print("value", eha.units.si("1 Hz/rev", "Hz/rev"), eha.units.si("3 Hz", "Hz"))
