-- long_map_unit.lua -- a map unit longer than the old 96-byte buffer: cut, it read as "rpm"
-- expect: exit 2
-- stderr: "units.speed"
local eha = require "ehalab"
local s, p = { 0, 200 }, { 0, 2.5e7 }
local function pm(flow, units)
  return eha.pump.map { displacement = "9.94 cm3/rev", flow_map = { speed = s, pressure = p, flow = flow, units = units },
    torque_map = { speed = s, pressure = p, torque = { { 0, 10 }, { 0, 10 } } } }
end
local p1 = pm({ { 0, 0 }, { 1e-4, 1e-4 } }, { speed = "rpm" .. (" "):rep(200) .. "x" })
