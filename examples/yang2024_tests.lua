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
