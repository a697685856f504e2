-- eha.design (issue 11, first step): the rating method against hand
-- calculations, Kloss at known slips, the iterations' convergence, the
-- requirements that cannot be met and bad input.  Run by tests/design.t.
local eha = require "ehalab"
local core = require "ehalab.core"
local test = require "ehalab.test"

local PI = math.pi
local req = { stall = "100 kN", op1 = { force = "40 kN", velocity = "60 mm/s" }, op2 = { force = "20 kN", velocity = "90 mm/s" },
              p_max = "20 MPa", stroke = "0.12 m" }
local pump = { leak_speed = 0.03, leak_pressure = "1e-12 m^3/(s*Pa)", eta_hm = 0.9 }

test.procedure("design: Kloss at known slips", function(t)
  local s_k = 0.25
  t:near("DES-KLOSS-SK", "M/M_k = 1 at the break-down slip", core._kloss(s_k, s_k), 1, 1e-15)
  t:near("DES-KLOSS-HALF", "M/M_k at s = s_k/2: 2 (1/2) / (1/4 + 1) = 0.8", core._kloss(s_k / 2, s_k), 0.8, 1e-15)
  t:near("DES-KLOSS-90", "the slip of M_90: s_k 0.9 / (1 + sqrt(0.19)) = 0.156718", core._kloss_slip(0.9, s_k),
         s_k * 0.9 / (1 + math.sqrt(0.19)), 1e-15)
  for _, m in ipairs { 0.1, 0.5, 0.9, 1 } do
    t:near("DES-KLOSS-INV-" .. m, "Kloss of the slip root gives back M/M_k = " .. m, core._kloss(core._kloss_slip(m, s_k), s_k), m, 1e-12)
  end
end)

test.procedure("design: EHA-SM against the hand calculation", function(t)
  local d = eha.design { architecture = "fpvs", requirements = req, pump = pump,
                         motor = { speed_max = "8000 rpm", op1_speed = 0.8, safety = 1.2, bus_voltage = "270 V", emf_share = 0.8 } }
  local A, K_Lin, K_Lp, eta = 100e3 / 20e6, 0.03, 1e-12, 0.9
  local n_max = 8000 * 2 * PI / 60
  local p1, p2 = 40e3 / A, 20e3 / A
  local D1 = (A * 0.06 + K_Lp * p1) / (0.8 * n_max * (1 - K_Lin))
  local D2 = (A * 0.09 + K_Lp * p2) / (n_max * (1 - K_Lin))
  local D = math.max(D1, D2)
  t:near("DES-SM-A", "A = F0 / p_max (m^2)", d.area, A, 1e-15)
  t:near("DES-SM-D", "V_g = max of eq 1 at OP1 and OP2 (m^3/rad)", d.displacement, D, 1e-12 * D)
  t:truth("DES-SM-POINT", "OP2 (90 mm/s at full speed) sizes the pump", d.rating.sizing_point == 2 and D2 > D1)
  local n1 = (A * 0.06 + K_Lp * p1) / (D * (1 - K_Lin))
  t:near("DES-SM-N1", "the speed at OP1 with that displacement (rad/s)", d.op[1].speed, n1, 1e-9 * n1)
  t:near("DES-SM-M1", "eq 2 at OP1: V_g p_L1 / eta_hm (N m)", d.op[1].torque, D * p1 / eta, 1e-12)
  t:near("DES-SM-M0", "(0): V_g p_max / eta_hm (N m)", d.op[0].torque, D * 20e6 / eta, 1e-10)
  t:near("DES-SM-N0", "(0): the creeping speed K_Lp p_max / (V_g (1 - K_Lin)) (rad/s)", d.op[0].speed,
         K_Lp * 20e6 / (D * (1 - K_Lin)), 1e-9)
  t:near("DES-SM-RATING", "the continuous rating S_DC max(M1, M2) without curves (N m)", d.rating.M_cont,
         1.2 * math.max(D * p1, D * p2) / eta, 1e-10)
  local K_M = 0.8 * 270 / n_max
  t:near("DES-SM-KM", "K_M = emf_share U / n_max (N m/A)", d.rating.K_M, K_M, 1e-12)
  t:near("DES-SM-I0", "the stall current M0 / K_M (A)", d.rating.I0, D * 20e6 / eta / K_M, 1e-9)
  -- a continuous curve: 1 up to half speed, falling to 0.6 at n_max
  local dc = eha.design { architecture = "fpvs", requirements = req, pump = pump,
                          motor = { speed_max = "8000 rpm", op1_speed = 0.8, continuous = { speed = { 0, 0.5, 1 }, torque = { 1, 1, 0.6 } } } }
  local x1, x2 = dc.op[1].speed / n_max, dc.op[2].speed / n_max
  local mc = function(x) return x <= 0.5 and 1 or 1 - 0.8 * (x - 0.5) end
  t:near("DES-SM-CURVE", "with the curve: max(M1 / m_c(n1), M2 / m_c(n2)) (N m)", dc.rating.M_cont,
         math.max(dc.op[1].torque / mc(x1), dc.op[2].torque / mc(x2)), 1e-10)
end)

test.procedure("design: the DC motor's least power, the settling requirement, JSON", function(t)
  local curve = { speed = { 0, 0.4, 1 }, torque = { 1, 1, 0.3 } }
  local function rated(share)
    return eha.design { architecture = "fpvs", requirements = req, pump = pump,
                        motor = { speed_max = "8000 rpm", op1_speed = share, continuous = curve } }
  end
  local best = rated("optimal")
  local lower = true
  for k = 1, 20 do
    local share = k / 20
    local ok, d = pcall(rated, share)
    if ok then lower = lower and best.rating.P_cont <= d.rating.P_cont * (1 + 1e-12) end
  end
  t:truth("DES-SM-OPT", string.format("the searched share %.4f needs no more power (%.0f W) than any of 20 shares",
          best.rating.op1_share, best.rating.P_cont), lower and best.rating.op1_share > 0 and best.rating.op1_share <= 1)
  -- the EHA study's flow method: K_v = ln(1/band)/t_s, v = K_v x_step, Q = A v
  local d = eha.design { architecture = "fpvs", pump = pump, motor = { speed_max = "188 rad/s" },
                         requirements = { stall = "49.8 kN", op1 = { force = "20 kN", velocity = "50 mm/s" }, p_max = "21 MPa",
                                          settling = { step = "50 mm", time = "1 s", band = 0.02 } } }
  local K_v = math.log(50) / 1
  t:near("DES-SETTLE-KV", "K_v = ln(1/0.02) / 1 s (1/s)", d.settling.K_v, K_v, 1e-12)
  t:near("DES-SETTLE-Q", "Q_max = A K_v x_step (m^3/s)", d.flow_max, 49.8e3 / 21e6 * K_v * 0.05, 1e-15)
  t:near("DES-SETTLE-OP2", "the settling speed becomes OP2's (m/s)", d.op[2].velocity, K_v * 0.05, 1e-12)
  local path = d:write_json("design.json")
  t:truth("DES-JSON", "the design's JSON is written (" .. tostring(path) .. ")", path ~= nil)
  local tab = d:table()
  t:truth("DES-TABLE", "the table carries the sheet and the rating", #tab.sheet == #d.sheet and tab.rating.D == d.displacement)
end)

test.procedure("design: EHA-SP, eq 3 and the eq 4 iteration", function(t)
  local d = eha.design { architecture = "vpfs", requirements = req, pump = pump,
                         motor = { sync_speed = "12000 rpm", breakdown_slip = 0.2, safety = 1.25, margin = 1 } }
  local r = d.rating
  local n_syn, s_k = 12000 * 2 * PI / 60, 0.2
  local A, K_Lin, K_Lp, eta = 100e3 / 20e6, 0.03, 1e-12, 0.9
  local s90 = s_k * 0.9 / (1 + math.sqrt(0.19))
  t:near("DES-SP-N90", "n_90 = (1 - s_90) n_syn (rad/s)", r.n_90, (1 - s90) * n_syn, 1e-9)
  local p1 = 40e3 / A
  local D1 = (A * 0.06 + K_Lp * p1) / (r.n_90 * (1 - K_Lin))
  t:near("DES-SP-MK1", "eq 3: S_AC M1 / 0.9 (N m)", r.M_k1, 1.25 * D1 * p1 / eta / 0.9, 1e-10)
  t:max("DES-SP-CONV", "eq 4 converged: its last change (rad/s)", r.residual, 1e-9 * n_syn)
  t:max("DES-SP-ITER", "eq 4's iterations", r.iterations, 50)
  -- at the converged OP2 speed the motor's Kloss torque is the pump's
  local m2 = core._kloss(1 - d.op[2].speed / n_syn, s_k) * r.M_k
  t:near("DES-SP-OP2", "OP2: the Kloss torque at n_2 equals the pump's M2 (N m)", m2, d.op[2].torque, 1e-8 * d.op[2].torque)
  t:near("DES-SP-MK", "M_kipp is the larger of eq 3 and eq 4 (N m)", r.M_k, math.max(r.M_k1, r.M_k2), 0)
  t:near("DES-SP-HOLD", "holding the stall load needs no motor torque", d.op[0].torque, 0, 0)
  local act = d:actuator { load = { mass = "500 kg" }, cylinder = { dead_volume = "2e-5 m3", line_volume = "5e-5 m3" }, reservoir = eha.reservoir { pressure = "5 bar" },
                           check = eha.valve.check { k = 7.5e-7, p_crack = "0.2 bar" },
                           pump = { wn = "157 rad/s", zeta = 0.7, stroke_time = "50 ms" },
                           motor = { stator_efficiency = 0.9, inertia = "6e-4 kg*m^2" },
                           control = eha.control.p { kp = 1, displacement_gain = 10 * d.area / n_syn } }
  local s = act:spec()
  t:near("DES-SP-ACT-MK", "the actuator's motor carries the rating (N m)", s.motor.breakdown_torque, r.M_k, 0)
  t:near("DES-SP-ACT-D", "the actuator's pump carries the displacement (m^3/rad)", s.pump.displacement, d.displacement, 0)
  t:near("DES-SP-ACT-A", "the actuator's cylinder carries the area (m^2)", s.cylinder.area, d.area, 0)
  local ok, step = pcall(act.step, act, { to = "3 mm", duration = "1 s" })
  t:truth("DES-SP-ACT-RUN", "the designed actuator runs a step", ok and step ~= nil, not ok and step or nil)
  local ok2, msg = pcall(function() local a = d:actuator { load = { mass = "500 kg" } }; return a end)
  t:truth("DES-SP-ACT-BAD", "a missing part is refused at the script's line: " .. tostring(msg),
          not ok2 and tostring(msg):find("design.lua:%d+: design:actuator: ") ~= nil and not tostring(msg):find("ehalab/design"))
end)

-- the message of a design that must fail
local function refused(spec)
  local ok, msg = pcall(function() local d = eha.design(spec); return d end)   -- not a tail call: the line is this file's
  return not ok and tostring(msg) or "(accepted)"
end

test.procedure("design: what cannot be met, and bad input", function(t)
  local sm_motor = { speed_max = "8000 rpm" }
  local cases = {
    { "DES-BAD-PMAX", "a load above what p_max gives the stall area", "OP1's load 120 kN (with the damper) needs 24 MPa, above p_max = 20 MPa",
      { architecture = "fpvs", requirements = { stall = "100 kN", op1 = { force = "120 kN", velocity = "60 mm/s" }, p_max = "20 MPa" },
        pump = pump, motor = sm_motor } },
    { "DES-BAD-ORDER", "OP points in the wrong order", "OP2 speed v2 = 40 mm/s is below the OP1 speed v1 = 60 mm/s",
      { architecture = "fpvs", requirements = { stall = "100 kN", op1 = { force = "40 kN", velocity = "60 mm/s" },
        op2 = { force = "10 kN", velocity = "40 mm/s" }, p_max = "20 MPa" }, pump = pump, motor = sm_motor } },
    { "DES-BAD-NEG", "a negative load", "the loads must be >= 0",
      { architecture = "fpvs", requirements = { stall = "100 kN", op1 = { force = "-5 kN", velocity = "60 mm/s" }, p_max = "20 MPa" },
        pump = pump, motor = sm_motor } },
    { "DES-BAD-CURVE", "a curve that rises with the speed", "must not rise with the speed",
      { architecture = "fpvs", requirements = req, pump = pump,
        motor = { speed_max = "8000 rpm", continuous = { speed = { 0, 0.5, 1 }, torque = { 1, 0.8, 0.9 } } } } },
    { "DES-BAD-REACH", "a curve that never reaches OP2", "never reaches it",
      { architecture = "fpvs", requirements = req, pump = pump,
        motor = { speed_max = "8000 rpm", continuous = { speed = { 0, 0.7, 0.75 }, torque = { 1, 1, 0 } } } } },
    { "DES-BAD-ARCH", "an unknown architecture", "'architecture' must be",
      { architecture = "cva", requirements = req } },
    { "DES-BAD-MOTOR", "an induction motor without its speed", "needs sync_speed, or supply_frequency and pole_pairs",
      { architecture = "vpfs", requirements = req, pump = pump, motor = { breakdown_slip = 0.2 } } },
    { "DES-BAD-OP1", "OP1 with both its force and its power", "needs its force or its power, one of them",
      { architecture = "fpvs", requirements = { stall = "1 kN", op1 = { force = "1 kN", power = "1 kW", velocity = 1 }, p_max = 1e7 },
        motor = sm_motor } },
    { "DES-BAD-UNIT", "a stall load in the wrong unit", "requirements.stall",
      { architecture = "fpvs", requirements = { stall = "3 m", op1 = { force = "1 kN", velocity = 1 }, p_max = 1e7 }, motor = sm_motor } },
    { "DES-BAD-KEY", "an unknown requirement", "unknown field 'stal'",
      { architecture = "fpvs", requirements = { stal = "1 kN" }, motor = sm_motor } },
  }
  for _, c in ipairs(cases) do
    local msg = refused(c[4])
    t:truth(c[1], c[2] .. " is refused: " .. msg, msg:find(c[3], 1, true) ~= nil and msg:find("design.lua:%d+:") ~= nil,
            "expected '" .. c[3] .. "' and this file's line")
  end
end)

test.procedure("design: step requirement bands (Frischemeier Fig 4 a)", function(t)
  local b = test.step_band({ rise_time = "0.2 s", overshoot = 5, settling_time = "0.5 s", band = 0.02 }, 2)
  t:truth("DES-BAND-EDGES", "the band's edges: 0 then 0.9 from the rise time, 0.98 after settling; 1.05 then 1.02",
          b.t[2] == 0.2 and b.lo[2] == 0 and b.lo[3] == 0.9 and b.t[4] == 0.5 and b.lo[5] == 0.98 and b.hi[1] == 1.05
          and b.hi[5] == 1.02 and b.t[6] == 2)
  local b2 = test.step_band({ overshoot = 1, band = 0.05 }, 1)
  t:truth("DES-BAND-OS", "after settling the upper edge is the smaller of band and overshoot (1.01)", b2.hi[6] == 1.01)
  local sm = require "frischemeier_eha_sm"
  local runs = t:step_bands(sm.actuator, { id = "DES-SB", load = "20 kN", duration = "1 s",
                                           limits = { rise_time = "0.3 s", overshoot = 5, settling_time = "0.6 s",
                                                      steady_state_error = "0.2 mm", band = 0.05 } })
  t:truth("DES-SB-RUNS", "three shares, unloaded and loaded: six runs", #runs == 6)
  t:near("DES-SB-TO", "the 10 % step of the 0.1 m stroke is 5 mm (m)", runs[3].to, 0.005, 1e-15)
  local ok, msg = pcall(function() local r = t:step_bands(sm.actuator, { limits = { rise = 1 } }); return r end)
  t:truth("DES-SB-BAD", "an unknown limit is refused: " .. tostring(msg), not ok and tostring(msg):find("unknown limit 'rise'", 1, true) ~= nil)
end)

test.procedure("design: requirements from a surface's load profile through the linkage", function(t)
  local rq, pts = eha.surface_requirements { deflection = { "-20 deg", "0 deg", "20 deg" },
    hinge_moment = { "8 kN*m", "2 kN*m", "8 kN*m" }, rate = "40 deg/s", lever_arm = "0.15 m", friction = "500 N",
    damper = 1e5 }
  local d20, w = 20 * PI / 180, 40 * PI / 180
  local arm = 0.15 * math.cos(d20)
  local v20 = arm * w
  local F20 = 8000 / arm + 500 + 1e5 * v20 ^ 2
  t:near("DES-SURF-F0", "OP0: the hinge moment over r cos(delta) at 20 deg, with friction and damper (N)", rq.stall, F20, 1e-9 * F20)
  t:near("DES-SURF-V2", "OP2: the largest speed r rate at 0 deg (m/s)", rq.op2.velocity, 0.15 * w, 1e-12)
  t:near("DES-SURF-F2", "OP2's force: 2 kN m / 0.15 m + friction + damper (N)", rq.op2.force, 2000 / 0.15 + 500 + 1e5 * (0.15 * w) ^ 2, 1e-9)
  t:near("DES-SURF-P1", "OP1: the largest power, here at 20 deg (W)", rq.op1.force * rq.op1.velocity, F20 * v20, 1e-9 * F20 * v20)
  t:near("DES-SURF-STROKE", "the stroke 2 r sin 20 deg (m)", rq.stroke, 2 * 0.15 * math.sin(d20), 1e-15)
  t:truth("DES-SURF-POINTS", "every point is reported", #pts == 3 and pts[2].x == 0)
  local ok, msg = pcall(function() local r = eha.surface_requirements { deflection = { 0, 1 }, hinge_moment = { 1 }, rate = 1, lever_arm = 1 }; return r end)
  t:truth("DES-SURF-BAD", "lists of different lengths are refused: " .. tostring(msg), not ok and tostring(msg):find("one length", 1, true) ~= nil)
end)

test.procedure("design: d:with re-sizes, and builds its actuator from the same parts", function(t)
  local d = eha.design { architecture = "fpvs", requirements = req, pump = pump, motor = { speed_max = "8000 rpm" } }
  local d2 = d:with { requirements = { p_max = "25 MPa" } }
  t:near("DES-WITH-A", "a higher p_max: A = F0 / 25 MPa (m^2)", d2.area, 100e3 / 25e6, 1e-15)
  t:near("DES-WITH-KEEP", "the rest as it was: OP1's speed (m/s)", d2.op[1].velocity, 0.06, 1e-15)
  local d3 = d:with { requirements = { op1 = { velocity = "70 mm/s" } } }
  t:near("DES-WITH-MERGE", "op1 = { velocity } keeps op1's force (N)", d3.op[1].force, 40e3, 1e-9)
  -- an OP1 stated by its power changed to a force: the force replaces the power, and back
  local dp = d:with { requirements = { op1 = { power = "3 kW" } } }
  t:near("DES-WITH-POWER", "op1 = { power = 3 kW } at 60 mm/s: F1 = P / v1 (N)", dp.op[1].force, 3e3 / 0.06, 1e-9)
  local df = dp:with { requirements = { op1 = { force = "45 kN" } } }
  t:near("DES-WITH-FORCE", "then op1 = { force = 45 kN }: the force replaces the power (N)", df.op[1].force, 45e3, 1e-9)
  local parts = { load = { mass = "500 kg" }, cylinder = { dead_volume = "2e-5 m3", line_volume = "5e-5 m3" },
                  motor = { resistance = "0.1 Ohm", inductance = "0.5 mH", inertia = "3e-4 kg*m^2", k_m = 0.25, u_max = "270 V", t_pwm = "0.1 ms",
                            i_max = "80 A" },
                  reservoir = eha.reservoir { pressure = "5 bar" }, check = eha.valve.check { k = 7.5e-7, p_crack = "0.2 bar" },
                  control = eha.control.p { kp = 1, speed_gain = 2e5 } }
  d:actuator(parts)
  local a2 = d:with({ requirements = { p_max = "25 MPa" } }):actuator()
  t:near("DES-WITH-ACT", "its actuator: the new area, from the first one's parts (m^2)", a2:spec().cylinder.area, 100e3 / 25e6, 1e-15)
end)

test.procedure("design: eq 1 on the pump's efficiency maps, iterated", function(t)
  local n_max = 8000 * 2 * PI / 60
  local A = 100e3 / 20e6
  -- eta_vol rising with the speed: 0.9 at standstill to 1.0 at n_max, whatever the pressure; eta_hm 0.9
  local vol = { speed = { 0, 1 }, pressure = { 0, 1 }, value = { { 0.9, 0.9 }, { 1.0, 1.0 } } }
  local hmm = { speed = { 0, 1 }, pressure = { 0, 1 }, value = { { 0.9, 0.9 }, { 0.9, 0.9 } } }
  local d = eha.design { architecture = "fpvs", requirements = req,
                         pump = { eta_vol_map = vol, eta_hm_map = hmm }, motor = { speed_max = n_max, op1_speed = 0.8 } }
  local eta = function(n) return 0.9 + 0.1 * n / n_max end
  local n1 = 0.8 * n_max
  local D1 = A * 0.06 / (n1 * eta(n1))
  local D2 = A * 0.09 / (n_max * eta(n_max))
  t:near("DES-MAP-D", "eq 1 with the map's eta_vol at OP1 and OP2: the larger (m^3/rad)", d.displacement, math.max(D1, D2),
         1e-12 * D1)
  local n = d.op[1].speed
  t:near("DES-MAP-FIX", "the speed at OP1 satisfies V_g n eta_vol(n) = A v1 (m^3/s)", d.displacement * n * eta(n), A * 0.06, 1e-12 * A * 0.06)
  t:truth("DES-MAP-ITER", "the fixed point took iterations (" .. d.rating.map_iterations .. ")", d.rating.map_iterations > 2)
  t:near("DES-MAP-M1", "eq 2 with the map's eta_hm (N m)", d.op[1].torque, d.displacement * 40e3 / A / 0.9, 1e-9)
  -- leakage that takes all the flow at low speed: eta_vol -0.2 at standstill, 0.5 at 0.2 n_max: n_0 = (0.2/0.7) 0.2 n_max
  local creep = { speed = { 0, 0.2, 1 }, pressure = { 0, 1 }, value = { { -0.2, -0.2 }, { 0.5, 0.5 }, { 0.95, 0.95 } } }
  local dc = eha.design { architecture = "fpvs", requirements = req, pump = { eta_vol_map = creep, eta_hm = 0.9 },
                          motor = { speed_max = n_max } }
  t:near("DES-MAP-N0", "the creeping speed where the map's eta_vol at p_max is 0 (rad/s)", dc.op[0].speed, 0.2 / 0.7 * 0.2 * n_max,
         1e-9 * n_max)
  local ok, msg = pcall(function() local x = eha.design { architecture = "fpvs", requirements = req,
    pump = { eta_vol_map = { speed = { 0, 1 }, pressure = { 0, 1 }, value = { { 0.9 }, { 1, 1 } } } }, motor = { speed_max = n_max } }; return x end)
  t:truth("DES-MAP-BAD", "a map row with a missing value is refused: " .. tostring(msg), not ok and tostring(msg):find("row 1 needs 2 values", 1, true) ~= nil)
end)
