-- The valve-controlled position servo of issue 14: a peer simulator's
-- standard example, built as the issue states it, so that the two can be
-- timed side by side.  A fixed pump with leakage feeds a supply volume held
-- by a relief valve with a spool lag; a closed-centre 4/3 servo valve with
-- overlap, flanged on the supply and open to the tank (no lines), drives a
-- symmetric cylinder that moves 100 kg against a weak spring; a PI position
-- controller without anti-windup commands the spool.  Nothing damps it: no
-- leakage, no friction, no underlap.  It ends in a sustained limit cycle
-- (the issue: about +-12 mm near 24 Hz), so the solver can never coast.
--
--   ehalab test examples/position_servo.lua
--   local ps = require "position_servo"     ps.actuator, ps.run{...}, ps.cycle(r, t0, t1)
--
-- Pressures: ehalab's are gauge, the peer's absolute.  The issue's figures
-- are kept as numbers: the tanks and the start at 0.1 MPa, the relief
-- opening at 20 MPa above the reservoir (supply.pump's p_open is a rise
-- over it), and the issue's "about 21.85 MPa at full pump flow" is that
-- rise (the relief's law gives 21.851 MPa; read as the peer's absolute
-- pressure with p_open 20 MPa absolute, 21.849 MPa: the same figure).
local eha = require "ehalab"
local test = require "ehalab.test"

local A = 1e-3                       -- m^2, both sides
local K_v = 1e-3                     -- m/V: a +-10 V driver for the +-10 mm spool (the peer's valve
                                     -- takes the spool demand; this scale cancels, see control)
local P_RES = 0.1e6                  -- Pa, the tanks
local D, W = 25e-5 / (2 * math.pi), 200     -- m^3/rad (25e-5 m^3/rev), rad/s
local C_LEAK = 1e-12                 -- (m^3/s)/Pa, pump leakage
local P_OPEN = 20e6                  -- Pa above the reservoir
local MASS, SPRING = 100, 100        -- kg, N/m
local BETA, V_DEAD = 1e9, 3e-4       -- Pa, m^3 each side

local actuator = eha.actuator {
  architecture = "cva",
  -- beta 1e9 Pa, 890 kg/m^3; the viscosity is not used (no lines); the
  -- cavitation law keeps its defaults (the peer's is not stated)
  fluid = eha.fluid { bulk_modulus = BETA, density = 890 },
  -- the pump 25e-5 m^3/rev at 200 rad/s (7.96 L/s) leaking 1e-12 (m^3/s)/Pa;
  -- the relief cracking at 20 MPa with a 1 ms spool lag and supply.pump's
  -- orifice law at its default gradients (supply.h), the supply 1e-3 m^3
  supply = eha.supply.pump { displacement = "25e-5 m^3/rev", speed = "200 rad/s", leakage = C_LEAK,
                             volume = "1e-3 m^3", p_open = "20 MPa", time_constant = "1 ms" },
  -- no pipelines: port P is the supply node, port T the tank; no passages
  pressure_line = false, return_line = false, port_volume = 0,
  -- 4/3 closed centre: Cq 0.67, the full circumference of a 10 mm spool as
  -- area gradient, 0.1 mm overlap on every edge, +-10 mm, second order
  -- 200 rad/s, damping 1; no leakage (the default)
  valve = eha.servovalve.orifice { command_gain = K_v, stroke = "10 mm", cd = 0.67, area_gradient = math.pi * 0.010,
                                   underlap = "-0.1 mm", natural_freq = "200 rad/s", damping = 1 },
  -- stroke 1 m from x = 0 (the rod starts retracted), dead volume 3e-4 m^3
  -- each side, no leakage, no friction (no friction law given)
  cylinder = eha.cylinder { area = A, x_min = 0, x_max = "1 m", dead_volume = V_DEAD },
  load = { mass = MASS, spring = SPRING },   -- the spring to a fixed point at x = 0
  reservoir = eha.reservoir { pressure = P_RES },
  -- PI on the position error whose output u is the spool demand in metres:
  -- voltage_gain = 1/K_v turns u into the valve command that puts the spool
  -- at u (cva.h); clamped to +-10 mm, no anti-windup (the integrator is
  -- never held)
  control = eha.control.pi { kp = 0.0264249, ki = 0.000672426, voltage_gain = 1 / K_v, output_max = "10 mm",
                             anti_windup = false },
}

-- the issue's run: the reference 0.2 m from t = 0, 0.7 m from t = 1 s; the
-- rod at x = 0 with every pressure at 0.1 MPa (not at rest: the circuit is
-- switched on)
local function run(opts)
  opts = opts or {}
  return actuator:run { command = eha.signal.step { from = "0.2 m", to = "0.7 m", at = "1 s" },
                        duration = opts.duration or "3 s", dt = opts.dt or "0.1 ms", rtol = opts.rtol,
                        start = { x = 0, pressure = P_RES } }
end

-- The limit cycle of x over [t0, t1]: its half peak-to-peak amplitude (m),
-- its frequency (Hz) from the upward crossings of the mid-line (linearly
-- interpolated between samples: the period is the span of the first to the
-- last crossing over their count), and the mid-line (m).
local function cycle(r, t0, t1)
  local t, x = r:series("t"), r:series("x")
  local lo, hi = math.huge, -math.huge
  for i = 1, #t do
    if t[i] >= t0 and t[i] <= t1 then lo, hi = math.min(lo, x[i]), math.max(hi, x[i]) end
  end
  local mid, ups = 0.5 * (lo + hi), {}
  for i = 2, #t do
    if t[i - 1] >= t0 and t[i] <= t1 and x[i - 1] < mid and x[i] >= mid then
      ups[#ups + 1] = t[i - 1] + (mid - x[i - 1]) / (x[i] - x[i - 1]) * (t[i] - t[i - 1])
    end
  end
  if #ups < 3 then return 0.5 * (hi - lo), 0, mid end
  return 0.5 * (hi - lo), (#ups - 1) / (ups[#ups] - ups[1]), mid
end

-- The relief's steady rise at full pump flow by its stated law (supply.h),
-- solved here on its own: (dp - p_open) sqrt(dp) / (C_s + C_f dp) = D w -
-- C_l dp with C_s = sqrt(p_r)/k_cs, C_f = 1/(k_cf sqrt(p_r)), the defaults
-- k_cs = k_cf = 1e-8 (m^3/s)/Pa at p_r = 7 MPa.  Bisection.
local function relief_steady()
  local pr, kcs, kcf = 7e6, 1e-8, 1e-8
  local cs, cf = math.sqrt(pr) / kcs, 1 / (kcf * math.sqrt(pr))
  local lo, hi = P_OPEN, 2 * P_OPEN
  for _ = 1, 200 do
    local m = 0.5 * (lo + hi)
    if D * W - C_LEAK * m - (m - P_OPEN) * math.sqrt(m) / (cs + cf * m) > 0 then lo = m else hi = m end
  end
  return 0.5 * (lo + hi)
end

-- the hydraulic natural frequency about x (rad/s): beta A^2 (1/V_A + 1/V_B) / m
local function omega_h(x)
  return math.sqrt(BETA * A * A * (1 / (V_DEAD + A * x) + 1 / (V_DEAD + A * (1 - x))) / MASS)
end

local M = { actuator = actuator, run = run, cycle = cycle, relief_steady = relief_steady, omega_h = omega_h,
            step = 0.5, pump_flow = D * W }
if ... == "position_servo" then return M end

-- ------------------------------------------------------------ procedures

test.procedure("Position servo (issue 14): relief pressure, limit cycle, energy balance", function(t)
  -- the relief at full pump flow: the valve shut (open loop at 0 V, the
  -- spool centred inside its overlap) and the supply settled from rest
  local rs = assert(actuator:run { mode = "open", command = 0, duration = "0.2 s", dt = "1 ms" })
  local rise = rs:final("p_S") - P_RES
  t:near("PS-RELIEF-LAW", "relief rise at full pump flow against its law solved apart (Pa)", rise, relief_steady(),
         1e-6 * relief_steady())
  t:near("PS-RELIEF-ISSUE", "relief rise at full pump flow: the issue's 21.85 MPa", rise, "21.85 MPa", "0.01 MPa")
  t:near("PS-RELIEF-FLOW", "the relief passes the pump flow less the leakage (m^3/s)", rs:final("q_relief"),
         D * W - C_LEAK * rise, 1e-6 * D * W)

  local r = assert(run())
  local amp, f, mid = cycle(r, 2, 3)
  print(string.format("limit cycle over 2-3 s: +-%.2f mm at %.2f Hz about %.4f m (hydraulic mode at 0.7 m: %.1f Hz); "
    .. "%d steps, %d RHS calls, %.1f ms", amp * 1e3, f, mid, omega_h(0.7) / (2 * math.pi), r.stats.steps,
    r.stats.rhs_calls, r.stats.wall_time * 1e3))
  -- the issue's figures come from the peer simulator, an independent
  -- reference, given to two digits ("about", "near"); the cycle's low side
  -- cavitates (free gas up to ~1 %), whose law the peer does not share:
  -- +-1.5 mm and +-1.5 Hz
  t:near("PS-CYCLE-AMP", "limit-cycle amplitude over 2-3 s against the issue's +-12 mm (m)", amp, "12 mm", "1.5 mm")
  t:near("PS-CYCLE-FREQ", "limit-cycle frequency over 2-3 s against the issue's 24 Hz", f, 24, 1.5)
  t:near("PS-CYCLE-MID", "the cycle is about the command 0.7 m (m)", mid, "0.7 m", "5 mm")
  t:max("PS-BAL", "energy balance residual of the 3 s run", math.abs(r.balance.relative), 1e-6)
end)

return M
