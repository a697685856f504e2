-- command_returns_nan.lua -- a command function that returns NaN: no NaN deep in the simulation
-- expect: exit 0 1 2
-- stderr: "command"
-- nostdout: "ran true"
local eha = require "ehalab"
local act = require "act" ()
local r = act:run { duration = "0.05 s", command = function(t) return 0/0 end }
print("ran", r and r.ok)
