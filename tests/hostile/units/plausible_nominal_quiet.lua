-- plausible_nominal_quiet.lua -- the tests' actuator and its step draw no warning
-- expect: exit 0
-- stdout: "ran"
-- nostderr: "warning"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
print("ran")
