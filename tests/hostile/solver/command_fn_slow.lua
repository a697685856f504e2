-- command_fn_slow.lua -- a command function that loops: stopped by the time limit inside the run
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "time limit"
-- time: 12
local eha = require "ehalab"
local act = require "act" ()
local r = act:run { duration = "0.05 s", command = function(t) while true do end end }
