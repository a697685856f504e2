-- bode_negative_freq.lua -- act:bode at -1 Hz is refused
-- expect: exit 2
-- stderr: "freq"
local eha = require "ehalab"
local act = require "act" ()
act:bode { frequencies = { -1 }, amplitude = "1 mm" }
