-- describe_nil.lua -- eha.describe()
-- expect: exit 2
-- stderr: "describe" "expected a string"
local eha = require "ehalab"
local d = eha.describe()
