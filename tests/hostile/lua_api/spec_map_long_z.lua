-- spec_map_long_z.lua -- a pump map with 20000 z values on a 2 by 2 grid (issue 12: heap overflow in copy_array)
-- expect: exit 2
-- stderr: "flow_map"
local eha = require "ehalab"
local z = {}
for i = 1, 20000 do z[i] = i end
local p = eha.pump.map { displacement = "9.94 cm3/rev", flow_map = { x = { 0, 200 }, y = { 0, 2.5e7 }, z = z },
  torque_map = { x = { 0, 200 }, y = { 0, 2.5e7 }, z = { 0, 10, 0, 10 } } }
local act = require "act" { actuator = { pump = p } }
