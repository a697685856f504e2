-- int_count_inf.lua -- an infinite count
-- expect: exit 2
-- stderr: "measure" "whole number"
local eha = require "ehalab"
local act = require "act" ()
local b = act:bode { frequencies = { 1 }, amplitude = "2 %", measure = math.huge }
