-- c_find_command_fn.lua -- a command function stuck in C inside a simulation
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "inside a C function (string.find)"
-- time: 15
local act = require "act" ()
act:run { command = function(t) string.find(("a"):rep(60), ("a-"):rep(12) .. "b"); return 0 end, duration = "0.1 s" }
