-- step_duration_wrong_dim.lua -- a duration in metres
-- expect: exit 2
-- stderr: "duration" "time"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "1 m" }
print("ran", r)
