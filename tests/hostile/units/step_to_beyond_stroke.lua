-- step_to_beyond_stroke.lua -- a step target of 1 km on a 0.1 m stroke
-- expect: exit 2
-- stderr: "stroke"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 km", duration = "0.1 s" }
print("ran", r)
