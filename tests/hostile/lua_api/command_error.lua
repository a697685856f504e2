-- command_error.lua -- an error in a command function points at the function's line
-- expect: exit 1 2
-- stderr: "command_error.lua:8: command broke"
-- nostdout: "ran true"
local eha = require "ehalab"
local act = require "act" ()
local r = act:run { duration = "0.05 s", command = function(t)
  if t > 0.01 then error("command broke") end
  return 0.001
end }
print("ran")
