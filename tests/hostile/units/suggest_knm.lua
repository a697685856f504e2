-- suggest_knm.lua -- "12 kNm" suggests kN m, not km
-- expect: exit 2
-- stderr: "did you mean 'kN m'?"
-- nostderr: "'km'"
local eha = require "ehalab"
print(eha.units.parse("12 kNm"))
