-- max_step_tiny.lua -- max_step = 1e-300 s: refused, or stopped by the time limit, never a hang
-- expect: exit 0 1 2
-- args: --time-limit 1
-- nostdout: "result true"
-- time: 15
local eha = require "ehalab"
local act = require "act" ()
local r, e = act:step { to = "1 mm", duration = "0.05 s", max_step = 1e-300 }
print("result", r and r.ok, e)
