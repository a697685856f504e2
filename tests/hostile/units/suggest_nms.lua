-- suggest_nms.lua -- "3 Nms" suggests Nm s
-- expect: exit 2
-- stderr: "did you mean 'Nm s'?"
local eha = require "ehalab"
print(eha.units.parse("3 Nms"))
