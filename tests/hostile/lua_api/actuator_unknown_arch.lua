-- actuator_unknown_arch.lua -- an unknown architecture names the known ones
-- expect: exit 2
-- stderr: "warp" "fpvs"
local eha = require "ehalab"
eha.actuator { architecture = "warp" }
