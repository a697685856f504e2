-- int_bode_n_fraction.lua -- 2.5 Bode frequencies
-- expect: exit 2
-- stderr: "frequencies.n" "whole number"
local eha = require "ehalab"
local act = require "act" ()
local b = act:bode { frequencies = { from = "1 Hz", to = "2 Hz", n = 2.5 }, amplitude = "2 %" }
