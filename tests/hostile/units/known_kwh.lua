-- known_kwh.lua -- kWh is a symbol of its own, not split
-- expect: exit 0
-- stdout: "3600000.0"
local eha = require "ehalab"
print(eha.units.parse("1 kWh"))
