-- The test conditions of Yang et al. 2024 that both of its prototypes run
-- (examples/yang2024_eha.lua and examples/yang2024_cva.lua), and the two
-- measurements their procedures take, kept in one place so that the EHA and
-- the CVA are compared on exactly the same tests.
--   local yt = require "yang2024_tests"
local M = {}

-- Table 3, load amplitudes x 10 (doc/papers.md, "Yang 2024"); the force leads the displacement
-- by 90 degrees, F = F0 cos(2 pi f t), in phase with the velocity: the
-- cylinder always works against it.
M.spectrum = {
  { id = "a", f = 0.1, x0 = 37.5e-3, F0 = 50e3 },
  { id = "b", f = 0.2, x0 = 25e-3, F0 = 30e3 },
  { id = "c", f = 0.5, x0 = 5e-3, F0 = 20e3 },
  { id = "d", f = 1.0, x0 = 5e-3, F0 = 20e3 },
  { id = "e", f = 3.0, x0 = 2.5e-3, F0 = 10e3 },
}

-- Table 4: open-loop velocity steps against a constant load (the force
-- opposes the motion): initial and terminal velocities, load
M.steps = {
  { id = "a", v0 = 0, v1 = 20e-3, F = 50e3 },
  { id = "b", v0 = 0, v1 = 30e-3, F = 100e3 },
  { id = "c", v0 = 20e-3, v1 = 0, F = 50e3 },
  { id = "d", v0 = 30e-3, v1 = 0, F = 100e3 },
}

-- the velocity steps are commanded at this time (the procedures run 0.1 s at v0 first)
M.step_at = 0.1

-- Yang's loading rig (section 3, Fig 8): a double-rod loading cylinder
-- with its own servo valve, force closed by PID + velocity feedforward.
-- Table 12: piston 100 mm, rod 63 mm, stroke 300 mm, valve 45 L/min with a
-- response time <= 10 ms.  Table 5's loading-platform gains per test, read
-- in V/kN, V/(kN s), V s/kN and V per mm/s against a 10 V valve (rig.h
-- shows why these units: kf opens the valve for exactly the flow the
-- chambers need to follow the rod).  Not given, chosen: the supply
-- 31.5 MPa, the pressure at which the rig reaches Table 12's 150 kN; each
-- chamber the half stroke's 0.71 L plus 0.1 L of hose; the spool's first-
-- order lag 4.3 ms, 90 % of a step in the valve's 10 ms.
local RIG_GAINS = {
  a = { kp = 10, ki = 3.5, kd = 0.1, kf = 0.063 }, b = { kp = 10, ki = 4.2, kd = 0.12, kf = 0.082 },
  c = { kp = 12, ki = 4.4, kd = 0.15, kf = 0.09 }, d = { kp = 12, ki = 4.4, kd = 0.15, kf = 0.09 },
  e = { kp = 15, ki = 5.2, kd = 0.2, kf = 0.11 },
}
function M.rig(id)
  local eha = require "ehalab"
  local g = assert(RIG_GAINS[id], "no rig gains for test " .. tostring(id))
  local area = math.pi / 4 * (0.1 ^ 2 - 0.063 ^ 2)
  return eha.rig { area = area, volume = area * 0.15 + 1e-4, supply_pressure = "31.5 MPa", rated_flow = "45 L/min",
                   time_constant = "4.3 ms", kp = g.kp .. " V/kN", ki = g.ki .. " V/(kN*s)", kd = g.kd .. " V*s/kN",
                   kf = g.kf .. " V*s/mm" }
end

-- largest |x - x_ref| from t_from on (the last period of a load-spectrum run)
function M.tracking_error(r, t_from)
  local err = 0
  local ts, xs, xr = r:series("t"), r:series("x"), r:series("x_ref")
  for k = 1, r.n do
    if ts[k] >= t_from then err = math.max(err, math.abs(xs[k] - xr[k])) end
  end
  return err
end

-- the fundamental of the rod position against the command over whole
-- periods from t_from: amplitude error (m, |x| - |x_ref|) and phase error
-- (rad, x after x_ref is negative)
function M.tracking(r, f, t_from)
  local ax, px = r:harmonic("x", f, t_from)
  local ar, pr = r:harmonic("x_ref", f, t_from)
  local dphi = (px - pr + math.pi) % (2 * math.pi) - math.pi
  return ax - ar, dphi
end

-- The velocity steps' response time: Yang calls it the rise (or fall) time
-- of the piston velocity without defining it further; read here as the
-- usual 10 % -> 90 % of the velocity change (doc/papers.md).
M.response_definition = "10 % to 90 % of the velocity change after the command step, linear between samples"

-- the time from 10 % to 90 % of the velocity change after the step, nil if
-- the velocity never gets there
function M.response_time(r)
  local ts, vs = r:series("t"), r:series("v")
  local v_start, v_end = r:value("v", M.step_at - 1e-3), r:final("v")
  local dv = v_end - v_start
  if dv == 0 then return nil end
  local t10, t90
  local u_prev, t_prev
  for k = 1, r.n do
    if ts[k] > M.step_at then
      local u = (vs[k] - v_start) / dv
      if not t10 and u >= 0.1 then
        t10 = u_prev and t_prev + (ts[k] - t_prev) * (0.1 - u_prev) / (u - u_prev) or ts[k]
      end
      if not t90 and u >= 0.9 then
        t90 = u_prev and t_prev + (ts[k] - t_prev) * (0.9 - u_prev) / (u - u_prev) or ts[k]
        break
      end
      u_prev, t_prev = u, ts[k]
    end
  end
  return t10 and t90 and t90 - t10 or nil
end

return M
