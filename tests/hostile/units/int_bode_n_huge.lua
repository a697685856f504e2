-- int_bode_n_huge.lua -- 2^53 Bode frequencies
-- expect: exit 2
-- stderr: "frequencies.n" "out of range"
local eha = require "ehalab"
local act = require "act" ()
local b = act:bode { frequencies = { from = "1 Hz", to = "2 Hz", n = 2^53 }, amplitude = "2 %" }
