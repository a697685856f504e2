-- bare_percent_not_force.lua -- "5 %" for a force: a unit was given, and it is dimensionless
-- expect: exit 2
-- stderr: "dimensionless" "force"
local eha = require "ehalab"
local l = eha.load { mass = 1, force = "5 %" }
