-- key_nul_map_field.lua -- a map field name with a NUL
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local fm = { speed = { 0, 200 }, pressure = { 0, 2.5e7 }, ["flow\0"] = {} }
local p = eha.pump.map { displacement = "9.94 cm3/rev", flow_map = fm, torque_map = fm }
