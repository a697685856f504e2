-- key_nul_family.lua -- eha.pump["map\0x"]
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local f = eha.pump["map\0x"]
