-- int_switches_fraction.lua -- 6.5 power switches
-- expect: exit 2
-- stderr: "switches"
local eha = require "ehalab"
local m = eha.motor.pmsm { pole_pairs = 4, switches = 6.5 }
