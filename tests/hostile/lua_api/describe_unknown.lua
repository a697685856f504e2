-- describe_unknown.lua -- eha.describe of an unknown kind
-- expect: exit 2
-- stderr: "unknown component kind 'nope'"
local eha = require "ehalab"
eha.describe("nope")
