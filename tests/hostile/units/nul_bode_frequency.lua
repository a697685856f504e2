-- nul_bode_frequency.lua -- a NUL in a Bode frequency
-- expect: exit 2
-- stderr: "NUL" "bode"
local eha = require "ehalab"
local act = require "act" ()
local b = act:bode { frequencies = { "1 Hz\0 junk" }, amplitude = "2 %" }
