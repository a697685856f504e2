-- meta_index_map.lua -- a pump map whose axes come through __index
-- expect: exit 2
-- stderr: "metatable" "flow_map"
local eha = require "ehalab"
local fm = setmetatable({ flow = { { 0, 0 }, { 1e-4, 1e-4 } } }, { __index = { speed = { 0, 200 }, pressure = { 0, 2.5e7 } } })
local tm = { speed = { 0, 200 }, pressure = { 0, 2.5e7 }, torque = { { 0, 10 }, { 0, 10 } } }
local p = eha.pump.map { displacement = "9.94 cm3/rev", flow_map = fm, torque_map = tm }
