-- sm.lua -- a small EHA-SM (fpvs, DC motor, linear pump, dry friction) for
-- the architecture tests; `require "sm" { control = ..., pump = ... }`
-- replaces whole components.
local eha = require "ehalab"
return function(over)
  over = over or {}
  local A, D = 4.08e-3, 2e-6 / (2 * math.pi)
  return eha.actuator {
    architecture = over.architecture or "fpvs",
    motor = over.motor or eha.motor.dc { k_m = 0.2, resistance = "0.1 Ohm", inductance = "1 mH", inertia = "5e-4 kg*m^2",
      friction = "0.05 N*m", breakaway = "0.08 N*m", t_pwm = "0.2 ms", u_max = "270 V", i_max = "80 A" },
    pump = over.pump or eha.pump.linear { displacement = "2 cm3/rev", leak_speed = 0.03, leak_pressure = "2e-13 m^3/(Pa*s)" },
    cylinder = eha.cylinder { area = A, stroke = "0.1 m", dead_volume = "5e-5 m3", line_volume = "1e-4 m3",
      friction = eha.friction.coulomb { coulomb = "1 kN", breakaway = "1.5 kN", viscous = "2e4 N*s/m" } },
    load = { mass = "500 kg" },
    check = eha.valve.check { k = 7.5e-7, p_crack = "1 bar" },
    reservoir = eha.reservoir { pressure = "5 bar" },
    motor_speed = over.motor_speed,
    control = over.control or eha.control.pi { kp = 1, ki = 2, voltage_gain = 15 * 0.2 * A / D },
  }
end
