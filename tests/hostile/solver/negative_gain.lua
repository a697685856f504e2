-- negative_gain.lua -- kp = -2 (positive feedback) is refused with the accepted range
-- expect: exit 2
-- stderr: "kp" "-2" "> 0"
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.pi { kp = -2, ki = 0, flow_gain = "5.33e-3 m2/s" } } }
