-- nul_map_value.lua -- a NUL in one value of a pump map
-- expect: exit 2
-- stderr: "NUL" "flow"
local eha = require "ehalab"
local s, p = { 0, 200 }, { 0, 2.5e7 }
local function pm(flow, units)
  return eha.pump.map { displacement = "9.94 cm3/rev", flow_map = { speed = s, pressure = p, flow = flow, units = units },
    torque_map = { speed = s, pressure = p, torque = { { 0, 10 }, { 0, 10 } } } }
end
local p1 = pm({ { 0, "0 m3/s\0junk" }, { 1e-4, 1e-4 } })
