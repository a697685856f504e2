-- step_in_command.lua -- act:step inside a command function must not replace the outer run (issue 12)
-- expect: exit 2
-- stderr: "step_in_command.lua"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local inner
local r = act:run { duration = "0.05 s", command = function(t) if not inner then inner = act:step { to = "2 mm", duration = "0.01 s" } end return 0.001 end }
print("ran", r.ok)
