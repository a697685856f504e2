-- arch_number.lua -- architecture = 5
-- expect: exit 2
-- stderr: "architecture" "name"
local eha = require "ehalab"
local spec = (require "act")():spec()
spec.architecture = 5
local a = eha.actuator(spec)
