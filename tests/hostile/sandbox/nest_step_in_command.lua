-- nest_step_in_command.lua -- act:step inside a command function is refused (it would replace the outer run's command)
-- expect: exit 2
-- stderr: "act:step called inside a running simulation's command function"
local act = require "act" ()
act:run { command = function(t) act:step { to = "1 mm", duration = "0.01 s" }; return 0 end, duration = "0.1 s" }
