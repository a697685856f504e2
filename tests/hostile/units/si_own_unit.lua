-- si_own_unit.lua -- a quantity converted to its own unit always works: units.si("1 Hz/rev", "Hz/rev") is 1 (found by fuzz_units)
-- expect: exit 0
-- stdout: "value 1.0 3.0"
-- todo: new (h12corpus, fuzz_units): units.si("1 Hz/rev", "Hz/rev") raises "a frequency in cycles per second"
local eha = require "ehalab"
print("value", eha.units.si("1 Hz/rev", "Hz/rev"), eha.units.si("3 Hz", "Hz"))
