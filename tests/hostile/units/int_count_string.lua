-- int_count_string.lua -- a count option given as a string (was converted silently)
-- expect: exit 2
-- stderr: "measure" "whole number"
local eha = require "ehalab"
local act = require "act" ()
local b = act:bode { frequencies = { 1 }, amplitude = "2 %", measure = "3" }
