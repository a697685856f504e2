-- bode_empty.lua -- act:bode with no frequencies
-- expect: exit 2
-- stderr: "freq"
local eha = require "ehalab"
local act = require "act" ()
act:bode { frequencies = {}, amplitude = "1 mm" }
