-- max_step_negative.lua -- max_step = -1 ms is refused
-- expect: exit 2
-- stderr: "max_step"
local eha = require "ehalab"
local act = require "act" ()
act:step { to = "1 mm", duration = "0.05 s", max_step = "-1 ms" }
