-- actuator_number_arg.lua -- eha.actuator(5)
-- expect: exit 2
-- stderr: "actuator" "expected a table"
-- nostderr: "bad argument #"
local eha = require "ehalab"
local a = eha.actuator(5)
