-- command_fn_nan_late.lua -- a command function that turns NaN half way: the run stops there and says why, keeping what it had
-- expect: exit 0 1 2
-- stderr: "command"
-- nostdout: "result true"
local eha = require "ehalab"
local act = require "act" ()
local r, e = act:run { duration = "0.05 s", command = function(t) if t > 0.02 then return 0/0 end return 0.001 end }
print("result", r and r.ok, r and r.n, e)
