-- command_nan_signal.lua -- a pwl command with a NaN value is refused when made
-- expect: exit 2
-- stderr: "pwl"
-- nostdout: "made"
local eha = require "ehalab"
local act = require "act" ()
local s = eha.signal.pwl { t = { 0, 1 }, y = { 0, 0/0 } }
print("made")
