-- The 20 kN fixed-pump, variable-speed EHA of "A study of an electro-hydrostatic
-- actuator for aircraft application" (below "the EHA study"; how ehalab reads
-- it: doc/papers.md, section "The EHA study").  Every number says where it
-- comes from; numbers the paper does not give are chosen here and the reason
-- is written beside them.
--
--   require "eha_study_20kN"            -> the actuator (and .pump_maps, .params)
--   ehalab run examples/eha_study_20kN.lua   -> one 50 mm step, summarised
local eha = require "ehalab"

local MPa = 1e6
local D = 9.94e-6 / (2 * math.pi)   -- m^3/rad: 9.94 cm^3/rev, section 3

-- Pump maps.  The paper digitised flow, speed and torque maps from a Danfoss
-- datasheet (its Figs 1-2); the datasheet curves are not reproduced, so the
-- maps are built here from what the paper states:
--   * displacement 9.94 cm^3/rev and the motor's speed range, 0..188 rad/s
--     (the map runs to 200 rad/s so that the limit is inside it);
--   * pressure 0..25 MPa, up to the relief valves' opening pressure (Table 3);
--   * the laminar leakage law of eq. (2), q_loss = k_in * dp.  k_in is chosen
--     for a volumetric efficiency of 95 % at 21 MPa (the design pressure,
--     section 3) and 188 rad/s, typical of a gear pump of this size:
--     k_in = 0.05 * D * 188 / 21e6 = 7.08e-13 m^3/(s Pa);
--   * the torque map is the ideal torque D*dp plus friction: a pressure-
--     proportional part of 6 % (gear flank and bearing load), 0.3 N m of
--     seal and bearing drag, and 2e-3 N m s/rad of viscous drag: the
--     hydro-mechanical efficiency is 92.5 % at 21 MPa and 188 rad/s.
-- The speed map (which speed gives a wanted flow at a pressure, Fig. 2b) is
-- not given: ehalab inverts the flow map for it.
local k_in = 0.05 * D * 188 / (21 * MPa)
local speeds, pressures = {}, {}
for i = 0, 8 do speeds[#speeds + 1] = 25 * i end          -- 0 .. 200 rad/s
for j = 0, 5 do pressures[#pressures + 1] = 5 * MPa * j end  -- 0 .. 25 MPa
local flow, torque = {}, {}
for i, w in ipairs(speeds) do
  flow[i], torque[i] = {}, {}
  for j, p in ipairs(pressures) do
    flow[i][j] = D * w - k_in * p                          -- eq. (1)-(2)
    torque[i][j] = D * p * 1.06 + 0.3 + 2e-3 * w
  end
end

local pump = eha.pump.map {
  displacement = "9.94 cm3/rev",                          -- section 3
  drain = "2.5e-12 m^5/(N*s)",                            -- Table 3 (the text's 2.5e-1 is a slip, doc/papers.md)
  flow_map = { speed = speeds, pressure = pressures, flow = flow },
  torque_map = { speed = speeds, pressure = pressures, torque = torque },
}

local act = eha.actuator {
  architecture = "fpvs",
  fluid = eha.fluid { bulk_modulus = "1.3e9 Pa" },        -- Table 3
  -- motor and speed controller as a 2nd-order lag: wn = 20 rad/s, zeta = 1,
  -- maximum available speed 188 rad/s (section 3)
  motor = eha.motor.lag2 { wn = "20 rad/s", zeta = 1, speed_max = "188 rad/s" },
  pump = pump,
  cylinder = eha.cylinder {
    area = "23.72 cm2",                                   -- section 3 and Table 3
    stroke = "0.1 m",                                     -- Table 3; x = 0 at mid-stroke ("centralized")
    dead_volume = "3e-5 m3",                              -- Table 3
    line_volume = "1e-3 m3",                              -- Table 3 "volume lines", taken per side
    leakage = "1e-14 m^5/(N*s)",                          -- Table 3, laminar piston leakage
    friction = eha.friction.lugre {                       -- Table 2 (Silva 2023)
      positive = { Fc = "271.65 N", Fs = "1364.15 N", vs = "0.006968 m/s",
                   sigma0 = "5e6 N/m", sigma1 = "0.1 N*s/m", sigma2 = "1712.65 N*s/m", alpha = 0.48 },
      negative = { Fc = "235.29 N", Fs = "1124.50 N", vs = "0.008257 m/s",
                   sigma0 = "2.5e6 N/m", sigma1 = "0.1 N*s/m", sigma2 = "1183.28 N*s/m", alpha = 0.67 },
    },
  },
  -- eq. (7): F = k x, k set to give the maximum force, 20 kN, at the maximum
  -- displacement from the centred start, 0.05 m: k = 4e5 N/m
  load = { mass = "100 kg", spring = "4e5 N/m" },         -- mass: Table 3
  relief = eha.valve.relief { p_open = "2.5e7 Pa", q_nom = "1.667e-3 m3/s" },  -- Table 3
  -- Table 3 gives the check valve "restriction coefficient" 7.5e-7 without a
  -- unit; read as the turbulent coefficient of q = k sqrt(dp) in
  -- m^3/(s Pa^0.5): 0.24 L/s at 1 bar, a plausible make-up valve.
  check = eha.valve.check { k = 7.5e-7, p_crack = "1e5 Pa" },                  -- Table 3
  reservoir = eha.reservoir { pressure = "1e6 Pa" },                           -- Table 3
  -- PI controller, kp = 2.2, ki = 0.3, error-to-flow gain 5.33e-3 m^2/s (section 3, Fig. 4)
  control = eha.control.pi { kp = 2.2, ki = 0.3, flow_gain = "5.33e-3 m2/s" },
}

if ... == "eha_study_20kN" then return act end

-- run as a script: one 50 mm step, the paper's maximum
local r, msg = act:step { to = "50 mm", duration = "10 s" }
if not r then error(msg) end
local m = r.metrics
print(string.format("50 mm step: rise %s, settling %s, overshoot %.2f %%, steady-state error %s",
  eha.format(m.rise_time, "s"), eha.format(m.settling_time, "s"), m.overshoot, eha.format(m.steady_state_error, "mm")))
print(eha.ledger_table(r))
return act
