-- actuator_string.lua -- eha.actuator("fpvs")
-- expect: exit 2
-- stderr: "ehalab: actuator_string.lua:5:" "actuator"
local eha = require "ehalab"
eha.actuator("fpvs")
