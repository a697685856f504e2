-- velocity_step_nan.lua -- act:velocity_step with a NaN velocity
-- expect: exit 2
-- stderr: "velocity"
local eha = require "ehalab"
local act = require "act" ()
act:velocity_step { velocity = 0/0, duration = "0.05 s" }
