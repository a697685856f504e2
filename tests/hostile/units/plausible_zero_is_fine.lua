-- plausible_zero_is_fine.lua -- zero spring and damping are plausible (none)
-- expect: exit 0
-- stdout: "built"
-- nostderr: "warning"
local eha = require "ehalab"
local l = eha.load { mass = 100, spring = 0, damping = 0 }
print("built")
