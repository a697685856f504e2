-- step_to_nan.lua -- a NaN step target
-- expect: exit 2
-- stderr: "to"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = 0/0, duration = "0.1 s" }
print("ran", r)
