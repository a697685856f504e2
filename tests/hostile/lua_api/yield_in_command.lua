-- yield_in_command.lua -- a command function that yields: a clear error, not a crash
-- expect: exit 2
-- stderr: "yield"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local co = coroutine.wrap(function()
  return act:run { duration = "0.05 s", command = function(t) coroutine.yield(1) return 0 end }
end)
co()
print("ran")
