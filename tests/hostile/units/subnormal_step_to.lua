-- subnormal_step_to.lua -- act:step to a subnormal position
-- expect: exit 2
-- stderr: "subnormal" "to"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = 1e-320, duration = "0.05 s" }
