-- spring_negative.lua -- a negative load spring
-- expect: exit 2
-- stderr: "spring"
-- nostdout: "built"
local eha = require "ehalab"
local act = require "act" { actuator = { load = { mass = "100 kg", spring = "-4e5 N/m" } } }
print("built")
