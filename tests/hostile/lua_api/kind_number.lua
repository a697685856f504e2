-- kind_number.lua -- a component whose kind is a number
-- expect: exit 2
-- stderr: "kind" "load"
local eha = require "ehalab"
local spec = (require "act")():spec()
spec.load = { kind = 5, mass = 100 }
local a = eha.actuator(spec)
