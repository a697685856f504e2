-- key_nul_actuator_field.lua -- an actuator field name with a NUL
-- expect: exit 2
-- stderr: "NUL" "actuator"
local eha = require "ehalab"
local spec = (require "act")():spec()
spec["motor\0x"] = spec.motor
local a = eha.actuator(spec)
