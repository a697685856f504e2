-- linearize_deadband_nul.lua -- linearize deadband with a NUL
-- expect: exit 2
-- stderr: "NUL" "deadband"
local eha = require "ehalab"
local act = require "act" ()
local l = act:linearize { deadband = "outside\0x" }
