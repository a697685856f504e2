-- nest_step_in_load.lua -- a simulation inside a load function is refused
-- expect: exit 2
-- stderr: "called inside a running simulation's load function"
local act = require "act" ()
act:run { command = 0.001, load = function(t, x, v) act:step { to = "1 mm", duration = "0.01 s" }; return 0 end, duration = "0.1 s" }
