-- step_to_wrong_dim.lua -- a step target in pascal
-- expect: exit 2
-- stderr: "to" "length"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 MPa", duration = "0.1 s" }
print("ran", r)
