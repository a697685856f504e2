-- nest_linearize_in_command.lua -- act:linearize inside a command function is refused
-- expect: exit 2
-- stderr: "act:linearize called inside a running simulation"
local act = require "act" ()
act:run { command = function(t) act:linearize {}; return 0 end, duration = "0.1 s" }
