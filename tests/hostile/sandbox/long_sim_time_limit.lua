-- long_sim_time_limit.lua -- a long simulation in C stops at the time limit with a message
-- expect: exit 1 2
-- args: --time-limit 1
-- stderr: "time limit"
-- nostdout: "ran true"
-- time: 15
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "20000 s", dt = "1 s", max_step = "1 ms" }
print("ran", r.ok)
