-- pwl_length_mismatch.lua -- pwl t and y of different lengths
-- expect: exit 2
-- stderr: "pwl"
-- nostdout: "made"
local eha = require "ehalab"
local s = eha.signal.pwl { t = { 0, 1, 2 }, y = { 0, 1 } }
print("made")
