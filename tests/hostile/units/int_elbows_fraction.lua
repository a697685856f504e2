-- int_elbows_fraction.lua -- 2.5 elbows in a line
-- expect: exit 2
-- stderr: "n_elbows"
local eha = require "ehalab"
local l = eha.line { length = "1 m", diameter = "8 mm", n_elbows = 2.5 }
