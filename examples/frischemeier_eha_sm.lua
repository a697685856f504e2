-- EHA-SM of Frischemeier (fixed pump, speed-variable brushless DC motor),
-- rated for the paper's example requirement (section 5.5): stall load
-- F_stall = 102 kN (OP0) and 3.9 kW of cylinder power at 80 mm/s (OP1),
-- P-controlled, with the parallel damping cylinder optional (Fig. 3, 8).
--
--   ehalab test examples/frischemeier_eha_sm.lua      the procedures below, TAP
--   local sm = require "frischemeier_eha_sm"          sm.actuator, sm.damped, sm.build{...}
--
-- The paper gives no component data (doc/papers.md), so every value below is a
-- rating made with the paper's own method (section 3: A_Z = F_stall/p_max,
-- eq. 1 for the displacement, eq. 2 for the motor torque) or a stated,
-- typical choice.
local eha = require "ehalab"
local test = require "ehalab.test"

-- Requirement, Frischemeier 5.5
local F_stall = 102e3          -- N, OP0
local P_max = 3.9e3            -- W, OP1 cylinder power ...
local v_1 = 0.080              -- m/s, ... at the maximum speed x_dot_1 = x_dot_max
local F_1 = P_max / v_1        -- 48.75 kN, the load at OP1

-- Rating (section 3).  p_max = 20.7 MPa (3000 psi): the pressure of the
-- central-hydraulic EHS the EHA replaces, so the cylinder keeps its size.
local p_max = 20.7e6
local A = F_stall / p_max      -- 4.928e-3 m^2: A_Z = F_stall / p_max
-- Pump leakage (eq. 10): K_Lin = 2 % of the displaced flow; K_Lp such that
-- the pressure-related leakage at p_max is 5 % of the OP1 flow, a usual
-- volumetric efficiency of a small axial piston pump.
local K_Lin = 0.02
local K_Lp = 0.05 * A * v_1 / p_max          -- 9.5e-13 m^3/(s Pa)
-- Eq. (1): D = A x_dot_1 / (n_1 eta_vol), with OP1 at 90 % of the motor's
-- 10 000 rpm (a common speed for 4 kW aerospace BLDC motors), solved with
-- the linear leakage law: D n (1 - K_Lin) - K_Lp p_L1 = A v_1
local n_max = 10000 * 2 * math.pi / 60       -- 1047 rad/s
local n_1 = 0.9 * n_max
local p_1 = F_1 / A                          -- 9.89 MPa at OP1
local D = (A * v_1 + K_Lp * p_1) / (n_1 * (1 - K_Lin))   -- 4.38e-7 m^3/rad = 2.75 cm^3/rev

-- The motor: 270 V DC bus (MIL-STD-704 HVDC).  K_M = 0.22 V s/rad keeps the
-- back-EMF at n_max (230 V) 40 V below the bus for the R I drop and control
-- margin; eq. (2) at OP1 then needs D p_1 = 4.3 N m, 20 A, and holding the
-- stall load (section 3.2, "(0)") D p_max = 9.1 N m, 41 A, short-term.
local K_M = 0.22

local function build(opts)
  opts = opts or {}
  return eha.actuator {
    architecture = "fpvs",
    -- effective bulk modulus of oil with hoses and housing compliance
    fluid = eha.fluid { bulk_modulus = "1.2e9 Pa" },
    motor = eha.motor.dc {
      k_m = K_M,                        -- N m/A = V s/rad (see above)
      resistance = "0.08 Ohm",          -- 139 W copper loss at the 41 A stall current
      inductance = "0.4 mH",            -- L/R = 5 ms, a slotted BLDC of this size
      inertia = "3e-4 kg*m^2",          -- rotor of a 4 kW, 10 000 rpm motor
      viscous = "1e-5 N*m*s", friction = "0.02 N*m", breakaway = "0.04 N*m",
      t_pwm = "0.1 ms",                 -- a 10 kHz PWM stage averaged over one period (5.3)
      u_max = "270 V",                  -- the bus
      i_max = "60 A",                   -- the drive's peak current, ~1.5 x the stall current
      eta_pwm = 0.97,
    },
    pump = eha.pump.linear {
      displacement = D,                 -- eq. (1), above: 2.75 cm^3/rev
      leak_speed = K_Lin, leak_pressure = K_Lp,   -- eq. (10), above
      inertia = "5e-5 kg*m^2", viscous = "2e-5 N*m*s", friction = "0.1 N*m",  -- awarded to the shaft (5.2)
    },
    cylinder = eha.cylinder {
      area = A,                         -- A_Z = F_stall / p_max
      stroke = "0.1 m",                 -- +-50 mm about mid-stroke
      dead_volume = "2e-5 m3",          -- per chamber
      line_volume = "5e-5 m3",          -- V_pipe + V_g + V_tot,P per side (5.1)
      -- 5.1: Coulomb friction F_Z,fric, also static, plus viscous d_Z.  1 % of
      -- the stall load sliding, 1.5 % break-away, 400 N at 80 mm/s viscous.
      friction = eha.friction.coulomb { coulomb = "1 kN", breakaway = "1.5 kN", viscous = "5000 N*s/m" },
    },
    -- the control surface's inertia reflected to the rod: 10^3 kg is the
    -- order of a large aileron or spoiler at its lever arm (not given)
    load = { mass = "1000 kg" },
    -- overpressure valves (5: "considered by a pump pressure limit"), set 6 %
    -- above p_max so that holding the stall load does not bleed through them
    relief = eha.valve.relief { p_open = "22 MPa", q_nom = "30 L/min" },
    check = eha.valve.check { k = 7.5e-7, p_crack = "0.2 bar" },
    reservoir = eha.reservoir { pressure = "5 bar" },
    -- damping mode of the parallel actuator (Fig. 3): F = k_by v^2, k_by so
    -- that it takes 10 % of F_1 at 80 mm/s
    damper = opts.damper and eha.damper { coefficient = 0.1 * F_1 / v_1 ^ 2 } or nil,
    -- P control only, as the EHS it is compared with (5.5): U = K_DC (w - x)
    -- through the PWM lag (5.3).  The loop gain K_v = K_DC D/(K_M A) is set
    -- "supposing the bypass cylinder has lost its damping function" (5.5):
    -- the undamped loop limit-cycles in this model from about 30 1/s, so
    -- K_v = 15 1/s keeps a gain margin of 2 in the nonlinear model.  It gives
    -- a first-order step response, t_s ~ 4/K_v.  That margin is the
    -- friction's: the linearised loop (act:linearize, Coulomb friction a
    -- constant while sliding) has its hydraulic mode, 66.8 Hz, at zeta =
    -- -0.005 for K_v = 15 and at the stability limit near K_v = 12 1/s; the
    -- rod's and shaft's Coulomb friction damp the small oscillation that would
    -- grow (with it removed the loop settles into a 0.2 mm limit cycle).
    -- examples/frischemeier_bode.lua shows both.
    control = eha.control.p { kp = 1, voltage_gain = (opts.kv or 15) * K_M * A / D },
  }
end

local M = {
  build = build,
  actuator = build(),
  damped = build { damper = true },
  requirement = { F_stall = F_stall, P_max = P_max, v_1 = v_1, F_1 = F_1, stroke = 0.1 },
}

if ... == "frischemeier_eha_sm" then return M end

-- ------------------------------------------------------------ procedures

-- Step responses (section 2): 5, 10 and 25 % of half the stop-to-stop
-- stroke, unloaded, with and without the damping cylinder.
test.procedure("EHA-SM: small steps, P control", function(t)
  for i, frac in ipairs { 0.05, 0.10, 0.25 } do
    local to = frac * 0.05
    for _, variant in ipairs { { "", M.actuator }, { " (damped)", M.damped } } do
      local r, msg = variant[2]:step { to = to, duration = "1 s", dt = "0.5 ms" }
      t:truth(string.format("SM-RUN-%d", i), string.format("%.1f mm step%s simulated", to * 1e3, variant[1]), r ~= nil, msg)
      if not r then return end
      local m = r.metrics
      t:max(string.format("SM-DYN-%d", i), string.format("settling time (2 %%), %.1f mm step%s", to * 1e3, variant[1]),
        m.settling_time, "0.35 s")   -- 4/K_v = 0.27 s and margin
      t:max(string.format("SM-OVS-%d", i), string.format("overshoot, %.1f mm step%s", to * 1e3, variant[1]),
        m.overshoot, 5)
      t:max(string.format("SM-PWR-%d", i), string.format("energy balance residual, %.1f mm step%s", to * 1e3, variant[1]),
        math.abs(r.balance.relative), 0.005)
    end
  end
end)

-- OP1: extending against F_1 = 48.75 kN the actuator reaches 80 mm/s and
-- 3.9 kW of cylinder power; the load is an external force opposing extension.
test.procedure("EHA-SM: OP1, 3.9 kW at 80 mm/s", function(t)
  local r, msg = M.actuator:run { command = eha.signal.step { from = "-45 mm", to = "45 mm" },
                                  load = F_1, duration = "1.5 s", dt = "1 ms" }
  t:truth("SM-OP1-RUN", "full-speed extension against 48.75 kN simulated", r ~= nil, msg)
  if not r then return end
  t:min("SM-OP1-V", "rod velocity against 48.75 kN", r:max("v"), "80 mm/s")
  t:min("SM-OP1-P", "cylinder output power F v", r:max("P_load"), "3.9 kW")
  -- at mid-stroke the motion is steady: the chain's efficiency there
  local t_mid
  for k = 1, r.n do if r:series("x")[k] > 0 then t_mid = r:series("t")[k]; break end end
  local eta = r:value("P_load", t_mid) / r:value("P_electrical", t_mid)
  t:min("SM-OP1-ETA", "electrical-to-cylinder efficiency at OP1", eta, 0.70)
  t:max("SM-OP1-I", "motor current at OP1 within the drive's 60 A", r:value("i_motor", t_mid), "60 A")
  print(string.format("OP1 at mid-stroke: %.1f mm/s, %.2f kW out, %.2f kW electrical, efficiency %.1f %%",
    r:value("v", t_mid) * 1e3, r:value("P_load", t_mid) / 1e3, r:value("P_electrical", t_mid) / 1e3, eta * 100))
  t:max("SM-OP1-BAL", "energy balance residual", math.abs(r.balance.relative), 0.005)
  print(eha.ledger_table(r))
end)

-- OP0: the stall load is held.  The command stays at mid-stroke while an
-- external force ramps to 102 kN; the P controller holds within 1 mm and
-- the load pressure carries the force without opening the relief valves.
test.procedure("EHA-SM: OP0, holding the 102 kN stall load", function(t)
  local r, msg = M.actuator:run { command = 0, duration = "2 s",
                                  load = eha.signal.ramp { from = 0, to = F_stall, at = "0.1 s", ["until"] = "1 s" } }
  t:truth("SM-OP0-RUN", "stall load ramp simulated", r ~= nil, msg)
  if not r then return end
  t:max("SM-OP0-X", "position deviation under 102 kN", math.abs(r:final("x")), "1 mm")
  t:within("SM-OP0-DP", "load pressure carries the stall load", r:final("dp") * A, F_stall * 0.98, F_stall * 1.02)
  t:max("SM-OP0-RLF", "relief valve flow while holding", math.abs(r:final("q_relief")), "0.01 L/min")
  t:max("SM-OP0-I", "holding current (stall torque / K_M)", r:final("i_motor"), "45 A")
  t:max("SM-OP0-BAL", "energy balance residual", math.abs(r.balance.relative), 0.005)
  print(string.format("holding 102 kN: %.0f W electrical, %.1f A, %.0f rad/s (leakage make-up)",
    r:final("P_electrical"), r:final("i_motor"), r:final("w")))
end)

return M
