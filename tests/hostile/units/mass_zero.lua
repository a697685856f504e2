-- mass_zero.lua -- a load mass of 0 kg
-- expect: exit 2
-- stderr: "mass"
-- nostdout: "built"
local eha = require "ehalab"
local act = require "act" { actuator = { load = { mass = 0 } } }
print("built")
