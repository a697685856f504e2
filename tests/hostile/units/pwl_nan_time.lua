-- pwl_nan_time.lua -- a pwl signal with a NaN time
-- expect: exit 2
-- stderr: "pwl"
-- nostdout: "made"
local eha = require "ehalab"
local s = eha.signal.pwl { t = { 0, 0/0, 1 }, y = { 0, 1, 1 } }
print("made")
