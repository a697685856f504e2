-- scale_underflow.lua -- "1 um^72" is 1e-432 m^72: refused like an overflow, not read as 0 (found by fuzz_units)
-- expect: exit 2
-- stderr: "range"
-- nostdout: "value 0.0"
local eha = require "ehalab"
local v, u = eha.units.parse("1 um^72")
print("value", v, u)
