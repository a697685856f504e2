-- nul_signal_value.lua -- a NUL in a signal's value
-- expect: exit 2
-- stderr: "NUL" "step"
local eha = require "ehalab"
local s = eha.signal.step { at = "0.1 s", to = "1 mm\0 km" }
