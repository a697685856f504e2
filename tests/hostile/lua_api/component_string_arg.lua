-- component_string_arg.lua -- eha.cylinder("23 cm2")
-- expect: exit 2
-- stderr: "cylinder" "table"
local eha = require "ehalab"
local c = eha.cylinder("23 cm2")
