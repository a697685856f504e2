-- arch_table.lua -- architecture = {}
-- expect: exit 2
-- stderr: "architecture"
local eha = require "ehalab"
local spec = (require "act")():spec()
spec.architecture = {}
local a = eha.actuator(spec)
