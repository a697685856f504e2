-- linearize_nan_point.lua -- act:linearize at a NaN operating point
-- expect: exit 2
-- stderr: "linearize"
local eha = require "ehalab"
local act = require "act" ()
act:linearize { x = 0/0 }
