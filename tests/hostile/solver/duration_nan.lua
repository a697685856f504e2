-- duration_nan.lua -- duration = NaN
-- expect: exit 2
-- stderr: "duration"
local eha = require "ehalab"
local act = require "act" ()
act:step { to = "1 mm", duration = 0/0 }
