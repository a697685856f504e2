-- pwl_unordered.lua -- a pwl signal whose times go back
-- expect: exit 2
-- stderr: "pwl"
-- nostdout: "made"
local eha = require "ehalab"
local s = eha.signal.pwl { t = { 0, 2, 1 }, y = { 0, 1, 1 } }
print("made")
