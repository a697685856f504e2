-- step_duration_negative.lua -- a negative duration
-- expect: exit 2
-- stderr: "duration"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "-1 s" }
print("ran", r)
