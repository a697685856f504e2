-- step_duration_zero.lua -- a zero duration
-- expect: exit 2
-- stderr: "duration"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = 0 }
print("ran", r)
