-- actuator_nil.lua -- eha.actuator(nil)
-- expect: exit 2
-- stderr: "ehalab: actuator_nil.lua:5:" "actuator"
local eha = require "ehalab"
eha.actuator(nil)
