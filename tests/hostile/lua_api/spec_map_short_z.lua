-- spec_map_short_z.lua -- a normalised map whose z is shorter than x by y
-- expect: exit 2
-- stderr: "flow_map" "z"
local eha = require "ehalab"
local act = require "act" ()
local spec = act:spec()
spec.pump.flow_map = { x = { 0, 200 }, y = { 0, 2.5e7 }, z = { 0, 1 } }
eha.actuator(spec)
