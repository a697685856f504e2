-- command_returns_string.lua -- a command function that returns a non-number
-- expect: exit 0 1 2
-- stderr: "command"
-- nostdout: "ran true"
local eha = require "ehalab"
local act = require "act" ()
local r = act:run { duration = "0.05 s", command = function(t) return "1 mm" end }
print("ran", r and r.ok)
