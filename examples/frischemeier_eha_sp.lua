-- EHA-SP of Frischemeier (servopump, uncontrolled induction motor at its
-- constant speed), rated for the same requirement as the EHA-SM example
-- (section 5.5): stall 102 kN (OP0), 3.9 kW at 80 mm/s (OP1), P-controlled,
-- with the parallel damping cylinder optional.
--
--   ehalab test examples/frischemeier_eha_sp.lua      the procedures below, TAP
--   local sp = require "frischemeier_eha_sp"          sp.actuator, sp.damped, sp.build{...}
--
-- The paper gives no component data (doc/papers.md): every value is a rating by
-- the paper's method (section 3.1: Kloss formula, M_90 = 0.9 M_kipp, eqs 1-3)
-- or a stated, typical choice.  The cylinder is the EHA-SM example's.
local eha = require "ehalab"
local test = require "ehalab.test"

local F_stall, P_max, v_1 = 102e3, 3.9e3, 0.080    -- Frischemeier 5.5
local F_1 = P_max / v_1                            -- 48.75 kN at OP1
local p_max = 20.7e6                               -- as the EHA-SM example: the EHS's 3000 psi
local A = F_stall / p_max                          -- A_Z = F_stall / p_max = 4.928e-3 m^2

-- The motor: 400 Hz aircraft network, 2 pole pairs, n_syn = 12 000 rpm;
-- break-down slip s_k = 0.25 (3.1: series with s_kipp <= 0.3 give their
-- maximum shaft power above 90 % of M_kipp).
local w_syn = 2 * math.pi * 400 / 2                -- 1256.6 rad/s
local s_k = 0.25
-- 3.1: the 'ultimate' design load M_90 = 0.9 M_kipp at n_90.  Kloss at
-- M/M_k = 0.9: s = s_k 0.9/(1 + sqrt(1 - 0.81)) = 0.157, n_90 = 0.843 n_syn.
local s_90 = s_k * 0.9 / (1 + math.sqrt(1 - 0.81))
local n_90 = (1 - s_90) * w_syn                    -- 1060 rad/s
-- Pump leakage as the EHA-SM's (eq. 10), and 92 % hydro-mechanical
-- efficiency at OP1 (eq. 2): the shaft power needed at OP1 is then
-- F_1 v_1 / (eta_vol eta_hm) ~ 4.4 kW, so M_kipp = S_AC P / (0.9 n_90) with
-- S_AC = 1.1 for the uncertainty of the motor curve (3.1).
local K_Lin, K_Lp = 0.02, 0.05 * A * v_1 / p_max
local p_1 = F_1 / A
local eta_vol = (A * v_1) / (A * v_1 + K_Lp * p_1 + K_Lin * A * v_1)
local P_shaft_1 = F_1 * v_1 / (eta_vol * 0.92)
local M_kipp = 1.1 * P_shaft_1 / n_90 / 0.9       -- ~5.1 N m
-- eq. (1) with OP1 at n_90: D_max = (A v_1 + K_Lp p_1) / (n_90 (1 - K_Lin)), and
-- 10 % more so that the P loop keeps authority at full speed
local D_max = 1.1 * (A * v_1 + K_Lp * p_1) / (n_90 * (1 - K_Lin))   -- ~4.3e-7 m^3/rad

local function build(opts)
  opts = opts or {}
  return eha.actuator {
    architecture = "vpfs",
    fluid = eha.fluid { bulk_modulus = "1.2e9 Pa" },   -- as the EHA-SM example
    motor = eha.motor.induction {
      supply_frequency = "400 Hz", pole_pairs = 2,      -- n_syn = f/p (3.1)
      breakdown_torque = M_kipp, breakdown_slip = s_k,
      inertia = "6e-4 kg*m^2",          -- rotor of a ~5 kW, 12 000 rpm motor
      -- the stationary curve includes the motor's friction (5.4); stator
      -- copper, iron and stray losses beyond the slip loss: 10 % of input
      stator_efficiency = 0.90,
    },
    pump = eha.pump.servo {
      displacement = D_max, leak_speed = K_Lin, leak_pressure = K_Lp,
      inertia = "1e-4 kg*m^2", viscous = "3e-5 N*m*s", friction = "0.15 N*m",   -- a swashplate pump's
      -- 5.2: the displacement loop as a PT2.  An electro-hydraulic
      -- swashplate control of this size: 25 Hz, zeta 0.7, 50 ms from zero to
      -- full displacement.
      wn = "157 rad/s", zeta = 0.7, stroke_time = "50 ms",
    },
    cylinder = eha.cylinder {
      area = A, stroke = "0.1 m", dead_volume = "2e-5 m3", line_volume = "5e-5 m3",
      friction = eha.friction.coulomb { coulomb = "1 kN", breakaway = "1.5 kN", viscous = "5000 N*s/m" },
    },
    load = { mass = "1000 kg" },
    relief = eha.valve.relief { p_open = "22 MPa", q_nom = "30 L/min" },
    check = eha.valve.check { k = 7.5e-7, p_crack = "0.2 bar" },
    reservoir = eha.reservoir { pressure = "5 bar" },
    damper = opts.damper and eha.damper { coefficient = 0.1 * F_1 / v_1 ^ 2 } or nil,
    -- 5.2: V_g,soll = K_Vg (w - x).  The loop gain K_v = K_Vg n_syn / A is set
    -- with the damping cylinder failed (5.5), at half the gain where the
    -- undamped loop starts to oscillate in this model.
    control = eha.control.p { kp = 1, displacement_gain = (opts.kv or 15) * A / w_syn },
  }
end

local M = {
  build = build,
  actuator = build(),
  damped = build { damper = true },
  rating = { A = A, D_max = D_max, M_kipp = M_kipp, w_syn = w_syn, n_90 = n_90 },
}

if ... == "frischemeier_eha_sp" then return M end

-- ------------------------------------------------------------ procedures

test.procedure("EHA-SP: small steps, P control", function(t)
  for i, frac in ipairs { 0.05, 0.10, 0.25 } do
    local to = frac * 0.05
    for _, variant in ipairs { { "", M.actuator }, { " (damped)", M.damped } } do
      local r, msg = variant[2]:step { to = to, duration = "1 s", dt = "0.5 ms" }
      t:truth(string.format("SP-RUN-%d", i), string.format("%.1f mm step%s simulated", to * 1e3, variant[1]), r ~= nil, msg)
      if not r then return end
      local m = r.metrics
      t:max(string.format("SP-DYN-%d", i), string.format("settling time (2 %%), %.1f mm step%s", to * 1e3, variant[1]),
        m.settling_time, "0.4 s")
      t:max(string.format("SP-OVS-%d", i), string.format("overshoot, %.1f mm step%s", to * 1e3, variant[1]),
        m.overshoot, 5)
      t:max(string.format("SP-PWR-%d", i), string.format("energy balance residual, %.1f mm step%s", to * 1e3, variant[1]),
        math.abs(r.balance.relative), 0.005)
    end
  end
end)

test.procedure("EHA-SP: OP1, 3.9 kW at 80 mm/s", function(t)
  local r, msg = M.actuator:run { command = eha.signal.step { from = "-45 mm", to = "45 mm" },
                                  load = F_1, duration = "1.5 s", dt = "1 ms" }
  t:truth("SP-OP1-RUN", "full-speed extension against 48.75 kN simulated", r ~= nil, msg)
  if not r then return end
  t:min("SP-OP1-V", "rod velocity against 48.75 kN", r:max("v"), "80 mm/s")
  t:min("SP-OP1-P", "cylinder output power F v", r:max("P_load"), "3.9 kW")
  -- the motor stays on the stable side of its curve (3.1: M < M_kipp)
  t:max("SP-OP1-M", "motor torque below the break-down torque", r:max("T_motor"), M_kipp)
  t:min("SP-OP1-N", "motor speed above the break-down speed", r:min("w"), (1 - s_k) * w_syn)
  local t_mid
  for k = 1, r.n do if r:series("x")[k] > 0 then t_mid = r:series("t")[k]; break end end
  local eta = r:value("P_load", t_mid) / r:value("P_electrical", t_mid)
  t:min("SP-OP1-ETA", "electrical-to-cylinder efficiency at OP1", eta, 0.65)
  t:max("SP-OP1-BAL", "energy balance residual", math.abs(r.balance.relative), 0.005)
  print(string.format("OP1 at mid-stroke: %.1f mm/s, %.2f kW out, %.2f kW electrical, efficiency %.1f %%, motor at %.0f rpm",
    r:value("v", t_mid) * 1e3, r:value("P_load", t_mid) / 1e3, r:value("P_electrical", t_mid) / 1e3, eta * 100,
    r:value("w", t_mid) * 60 / (2 * math.pi)))
  print(eha.ledger_table(r))
end)

-- OP0: 3: "holding the stall load is not relevant for the EHA-SP motor, as
-- the pump only delivers its inherent leakage by adjusting to a small V_g".
test.procedure("EHA-SP: OP0, holding the 102 kN stall load", function(t)
  local r, msg = M.actuator:run { command = 0, duration = "2 s",
                                  load = eha.signal.ramp { from = 0, to = F_stall, at = "0.1 s", ["until"] = "1 s" } }
  t:truth("SP-OP0-RUN", "stall load ramp simulated", r ~= nil, msg)
  if not r then return end
  t:max("SP-OP0-X", "position deviation under 102 kN", math.abs(r:final("x")), "1 mm")
  t:within("SP-OP0-DP", "load pressure carries the stall load", r:final("dp") * A, F_stall * 0.98, F_stall * 1.02)
  -- the displacement that covers the leakage: V_g n_0 = Q_verl,stall (3.1)
  local q_leak = K_Lp * r:final("dp") + K_Lin * math.abs(r:final("displacement") * r:final("w"))
  t:near("SP-OP0-VG", "holding displacement covers the pump leakage", r:final("displacement") * r:final("w"),
    q_leak, 0.05 * q_leak)
  t:max("SP-OP0-BAL", "energy balance residual", math.abs(r.balance.relative), 0.005)
  print(string.format("holding 102 kN: %.0f W electrical at %.3f %% displacement",
    r:final("P_electrical"), 100 * r:final("displacement") / D_max))
end)

return M
