-- sine_negative_freq.lua -- a sine of -5 Hz
-- expect: exit 2
-- stderr: "freq"
-- nostdout: "made"
local eha = require "ehalab"
local s = eha.signal.sine { amplitude = "1 mm", frequency = "-5 Hz" }
print("made")
