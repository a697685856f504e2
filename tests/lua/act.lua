-- act.lua -- the actuator the shell tests run: the 20 kN FPVS EHA of
-- examples/eha_study_20kN.lua, kept here so that edits to the example do not
-- change what these tests measure.  `require "act"` returns a builder:
--   local act = require "act" ()                -- the actuator
--   local act = require "act" { cylinder = {...} }  -- with fields replaced
-- (the replacement tables are merged into the component tables before the
-- constructors run, so a bad value is reported by the constructor).
local eha = require "ehalab"

local MPa = 1e6
local D = 9.94e-6 / (2 * math.pi)
local k_in = 0.05 * D * 188 / (21 * MPa)

local function maps()
  local speeds, pressures = {}, {}
  for i = 0, 8 do speeds[#speeds + 1] = 25 * i end
  for j = 0, 5 do pressures[#pressures + 1] = 5 * MPa * j end
  local flow, torque = {}, {}
  for i, w in ipairs(speeds) do
    flow[i], torque[i] = {}, {}
    for j, p in ipairs(pressures) do
      flow[i][j] = D * w - k_in * p
      torque[i][j] = D * p * 1.06 + 0.3 + 2e-3 * w
    end
  end
  return speeds, pressures, flow, torque
end

local function merge(base, over)
  for k, v in pairs(over or {}) do base[k] = v end
  return base
end

return function(over)
  over = over or {}
  local speeds, pressures, flow, torque = maps()
  local pump = eha.pump.map(merge({
    displacement = "9.94 cm3/rev",
    drain = "2.5e-12 m^5/(N*s)",
    flow_map = { speed = speeds, pressure = pressures, flow = flow },
    torque_map = { speed = speeds, pressure = pressures, torque = torque },
  }, over.pump))
  return eha.actuator(merge({
    architecture = "fpvs",
    fluid = eha.fluid { bulk_modulus = "1.3e9 Pa" },
    motor = eha.motor.lag2(merge({ wn = "20 rad/s", zeta = 1, speed_max = "188 rad/s" }, over.motor)),
    pump = pump,
    cylinder = eha.cylinder(merge({
      area = "23.72 cm2", stroke = "0.1 m", dead_volume = "3e-5 m3", line_volume = "1e-3 m3",
      leakage = "1e-14 m^5/(N*s)",
    }, over.cylinder)),
    load = { mass = "100 kg", spring = "4e5 N/m" },
    relief = eha.valve.relief { p_open = "2.5e7 Pa", q_nom = "1.667e-3 m3/s" },
    check = eha.valve.check { k = 7.5e-7, p_crack = "1e5 Pa" },
    reservoir = eha.reservoir { pressure = "1e6 Pa" },
    control = eha.control.pi { kp = 2.2, ki = 0.3, flow_gain = "5.33e-3 m2/s" },
  }, over.actuator))
end
