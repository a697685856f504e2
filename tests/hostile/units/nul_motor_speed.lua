-- nul_motor_speed.lua -- the actuator's motor_speed with a NUL
-- expect: exit 2
-- stderr: "NUL" "motor_speed"
local eha = require "ehalab"
local spec = (require "act")():spec()
spec.motor_speed = "100 rad/s\0x"
local a = eha.actuator(spec)
