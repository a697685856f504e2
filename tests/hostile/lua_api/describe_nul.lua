-- describe_nul.lua -- eha.describe("fluid\0x")
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local d = eha.describe("fluid\0x")
