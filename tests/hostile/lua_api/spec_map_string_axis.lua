-- spec_map_string_axis.lua -- a map axis that is a string
-- expect: exit 2
-- stderr: "flow_map"
local eha = require "ehalab"
local act = require "act" ()
local spec = act:spec()
spec.pump.flow_map = { x = "0 200", y = { 0, 2.5e7 }, z = { 0, 1, 2, 3 } }
eha.actuator(spec)
