-- nest_other_actuator.lua -- a run of another actuator inside a command function is refused too
-- expect: exit 2
-- stderr: "act:step called inside a running simulation"
local mk = require "act"
local a, b = mk(), mk()
a:run { command = function(t) b:step { to = "1 mm", duration = "0.01 s" }; return 0 end, duration = "0.1 s" }
