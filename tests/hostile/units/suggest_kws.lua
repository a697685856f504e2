-- suggest_kws.lua -- "5 kWs" suggests kW s
-- expect: exit 2
-- stderr: "did you mean 'kW s'?"
local eha = require "ehalab"
print(eha.units.parse("5 kWs"))
