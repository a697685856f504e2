-- meta_index_slot.lua -- a plain load table in an actuator, its mass through __index
-- expect: exit 2
-- stderr: "metatable" "load"
local eha = require "ehalab"
local spec = (require "act")():spec()
spec.load = setmetatable({}, { __index = { mass = 100 } })
local a = eha.actuator(spec)
