-- key_nul_option.lua -- an option name with a NUL
-- expect: exit 2
-- stderr: "NUL" "step"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { ["to\0x"] = "1 mm", duration = "0.05 s" }
