-- plausible_generic_force.lua -- a load force of -1e12 N: outside any force's magnitude
-- expect: exit 0
-- stderr: "warning" "force" "|value|"
local eha = require "ehalab"
local l = eha.load { mass = 100, force = -1e12 }
