-- describe_number.lua -- eha.describe(5)
-- expect: exit 2
-- stderr: "describe" "unknown component kind '5'"
local eha = require "ehalab"
local d = eha.describe(5)
