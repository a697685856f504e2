-- spec_kind_short_curve.lua -- a plain table naming kind motor.induction with a short torque list goes through the constructor (issue 12)
-- expect: exit 2
-- stderr: "motor.induction"
local eha = require "ehalab"
local act = require "act" ()
local spec = act:spec()
spec.motor = { kind = "motor.induction", curve = { speed = { 0, 1 }, torque = { 1 } } }
eha.actuator(spec)
