-- Benchmark (make bench): a 10 s closed-loop position step of every example
-- actuator.  Wall time of the simulation alone (r.stats.wall_time: CVODE,
-- the model, sampling and the power ledger; not Lua or start-up): the first
-- run and the minimum and median of `runs` runs, with the solver's work.
-- Under `ehalab test` each case runs once, as a smoke test with checks.
--
--   ehalab run examples/bench.lua [RUNS]
--   ehalab run examples/bench.lua sensitivity
local eha = require "ehalab"
local test = require "ehalab.test"
local core = require "ehalab.core"

-- `ehalab run examples/bench.lua sensitivity`: Yang's sensitivity study
-- alone (Tables 21-22, both actuators, on all cores), timed by scripts/bench
if (...) == "sensitivity" then
  local ys = require "yang2024_study"
  for _, model in ipairs(ys.models) do ys.sensitivity(model) end
  return
end

local runs = tonumber((...)) or 20
if core._testing() then runs = 1 end

local cases = {
  { "EHA study 20 kN (fpvs, lag2 motor, pump maps, LuGre)", function() return require "eha_study_20kN" end, "50 mm" },
  { "Frischemeier EHA-SM (fpvs, DC motor, P control)", function() return (require "frischemeier_eha_sm").actuator end, "12.5 mm" },
  { "Frischemeier EHA-SP (vpfs, induction motor, servopump)", function() return (require "frischemeier_eha_sp").actuator end, "12.5 mm" },
  { "Yang 2024 EHA (fpvs, PMSM, gear pump)", function() return (require "yang2024_eha").actuator end, "15 mm" },
  { "Yang 2024 CVA (cva, 28 MPa supply, lines, servo valve)", function() return (require "yang2024_cva").actuator end, "15 mm" },
}

local results = {}
for i, c in ipairs(cases) do
  local act = c[2]()
  local times, first = {}, nil
  for k = 1, runs do
    local r = assert(act:step { to = c[3], duration = "10 s" })
    times[k] = r.stats.wall_time
    first = first or r
  end
  table.sort(times)
  local s = first.stats
  results[i] = { name = c[1], step = c[3], first = first.stats.wall_time, min = times[1],
                 median = times[(runs + 1) // 2], s = s, balance = first.balance.relative }
  print(string.format("bench: %s, 10 s, %s step (%d samples at 1 ms)", c[1], c[3], s.samples))
  print(string.format("  wall time      first %.2f ms, min %.2f ms, median %.2f ms (of %d runs)",
    first.stats.wall_time * 1e3, times[1] * 1e3, times[(runs + 1) // 2] * 1e3, runs))
  print(string.format("  solver work    %d steps, %d RHS calls, %d Jacobians, %d error-test failures, %d events",
    s.steps, s.rhs_calls, s.jac_evals, s.err_test_fails, s.events))
  print(string.format("  energy balance residual %.2g of the input energy", first.balance.relative))
end

-- The benchmark model of issue 14 (examples/position_servo.lua): its 3 s
-- and 300 s runs at the default rtol (1e-6) and at 1e-5, output every 1 ms:
-- solver work, us per step, wall time per simulated second (which must not
-- grow with the length), and the position against a converged reference.
-- The reference is the 3 s run at rtol 1e-10, its own convergence the
-- largest difference to 1e-9.  Over 300 s a self-excited limit cycle's
-- phase drifts freely (any two integrators part after enough periods), so
-- the long run is compared by its cycle over the last second -- amplitude,
-- frequency, mid-line -- against the reference's over 2-3 s, and pointwise
-- over its first 3 s.  Under `ehalab test`: the 3 s run once, no reference.
local servo = require "position_servo"
local servo_rows, servo_balance = {}, {}
do
  local dt = "1 ms"
  local function max_diff(ra, rb, t1)
    local a, b, t = ra:series("x"), rb:series("x"), ra:series("t")
    local e = 0
    for k = 1, math.min(#a, #b) do if t[k] <= t1 then e = math.max(e, math.abs(a[k] - b[k])) end end
    return e
  end
  local ref, conv
  if not core._testing() then
    ref = assert(servo.run { rtol = 1e-10, dt = dt })
    conv = max_diff(ref, assert(servo.run { rtol = 1e-9, dt = dt }), 3)
    local amp, f, mid = servo.cycle(ref, 2, 3)
    print(string.format("bench: position servo (issue 14), reference rtol 1e-10 over 3 s: %d steps; max |x(1e-9) - x(1e-10)| "
      .. "= %.2g m; its cycle over 2-3 s +-%.3f mm at %.3f Hz about %.5f m", ref.stats.steps, conv, amp * 1e3, f, mid))
  end
  local lengths = core._testing() and { 3 } or { 3, 300 }
  for _, rt in ipairs(core._testing() and { 1e-6 } or { 1e-6, 1e-5 }) do
    for _, T in ipairs(lengths) do
      local n = T > 3 and 1 or runs
      local times, first = {}, nil
      for k = 1, n do
        local r = assert(servo.run { duration = T, rtol = rt, dt = dt })
        times[k] = r.stats.wall_time
        first = first or r
      end
      table.sort(times)
      local s, med = first.stats, times[(n + 1) // 2]
      servo_balance[#servo_balance + 1] = { first.balance.relative, rt }
      print(string.format("bench: position servo (issue 14), %g s at rtol %g (%d samples at 1 ms)", T, rt, s.samples))
      print(string.format("  wall time      first %.2f ms, min %.2f ms, median %.2f ms (of %d runs); %.2f ms per simulated s",
        first.stats.wall_time * 1e3, times[1] * 1e3, med * 1e3, n, med * 1e3 / T))
      print(string.format("  solver work    %d steps, %d RHS calls, %d Jacobians, %d error-test failures; %.2f us per step",
        s.steps, s.rhs_calls, s.jac_evals, s.err_test_fails, med / s.steps * 1e6))
      local row = { T = T, rtol = rt, steps = s.steps, rhs = s.rhs_calls, wall = med, us = med / s.steps * 1e6 }
      if ref then
        row.err = max_diff(ref, first, 3)
        local a0, f0, m0 = servo.cycle(ref, 2, 3)
        local a1, f1, m1 = servo.cycle(first, T - 1, T)
        print(string.format("  against the reference: max |x - x_ref| over 0-3 s %.3g m (%.3g %% of the 0.5 m step); cycle "
          .. "over the last second +-%.3f mm (ref %.3f), %.3f Hz (ref %.3f), mid %.5f m (ref %.5f)", row.err,
          100 * row.err / servo.step, a1 * 1e3, a0 * 1e3, f1, f0, m1, m0))
      end
      print(string.format("  energy balance residual %.2g of the input energy", first.balance.relative))
      servo_rows[#servo_rows + 1] = row
    end
  end
end

-- The frequency response (issue 9): a 25-frequency sine-dwell sweep,
-- 0.1 to 30 Hz at 2 % of the stroke, on the EHA-SM (goal: 0.5 s on 2
-- cores), and one linearisation at rest.  Under `ehalab test`: a shorter
-- sweep, as a smoke test.
local sm = (require "frischemeier_eha_sm").actuator
local sweep = core._testing() and { from = "1 Hz", to = "10 Hz", n = 3 } or { from = "0.1 Hz", to = "30 Hz", n = 25 }
local bode_times = {}
local bode
for k = 1, (core._testing() and 1 or math.max(1, runs // 4)) do
  bode = assert(sm:bode { frequencies = sweep, amplitude = "2 %" })
  bode_times[k] = bode.wall_time
end
table.sort(bode_times)
local steps = 0
for _, s in ipairs(bode.steps or {}) do steps = steps + s end
print(string.format("bench: sine dwell, EHA-SM, %d frequencies %.3g-%.3g Hz at 2 %% of the stroke", bode.n,
  bode.frequency[1], bode.frequency[bode.n]))
print(string.format("  wall time      min %.3f s, median %.3f s (of %d sweeps) on %d workers", bode_times[1],
  bode_times[(#bode_times + 1) // 2], #bode_times, bode.workers))
print(string.format("  solver work    %d steps in all", steps))
local lin_times = {}
local nlin = core._testing() and 3 or 200
local lin
for k = 1, nlin do
  local t0 = os.clock()
  lin = sm:linearize {}
  lin_times[k] = os.clock() - t0
end
table.sort(lin_times)
print(string.format("bench: linearisation, EHA-SM at rest: %d states, %d modes", #lin.states, #lin.eigen))
print(string.format("  time           min %.1f us, median %.1f us (of %d, CPU time, with the Lua result)", lin_times[1] * 1e6,
  lin_times[(nlin + 1) // 2] * 1e6, nlin))

-- A 1000-run parameter sweep (issue 10): a Latin hypercube over the
-- EHA-SM's pump displacement and controller gain, each run a short 0.2 s
-- step of 5 mm (cheap, so that the figure is the sweep's own cost: the
-- fork, the pipes and the JSON of each run, beside the simulation), at
-- workers = 1 (in this process) and on all cores (one worker process per
-- core).  Under `ehalab test`: 20 runs, as a smoke test.
local nsweep = core._testing() and 20 or 1000
local sm_spec = sm:spec()
local function sweep_on(workers)
  return eha.sweep {
    design = "lhs", samples = nsweep, seed = 1, workers = workers, progress = false,
    parameters = { { name = "pump.displacement", range = { 0.8 * sm_spec.pump.displacement, 1.2 * sm_spec.pump.displacement } },
                   { name = "control.kp", range = { 0.8, 1.2 } } },
    evaluate = function(x)
      local r = assert(sm:with(x):step { to = "5 mm", duration = "0.2 s", dt = "1 ms" })
      return { x_end = r:final("x"), i_peak = r:max("i_motor") }
    end }
end
local sweeps = { sweep_on(1), sweep_on(0) }
print(string.format("bench: sweep, EHA-SM, %d runs (lhs over pump.displacement and control.kp), a 0.2 s step each",
  nsweep))
for _, s in ipairs(sweeps) do
  print(string.format("  workers %-6d %.3f s, %.1f runs/s, %.1f runs/s per core", s.workers, s.wall_time,
    s.n / s.wall_time, s.n / s.wall_time / s.workers))
end

test.procedure("bench cases run and close their ledger", function(t)
  for i, r in ipairs(results) do
    t:max(string.format("BENCH-%d", i), r.name .. ": energy balance residual", math.abs(r.balance), 0.005)
  end
  for i, b in ipairs(servo_balance) do
    t:max(string.format("BENCH-SERVO-%d", i), string.format("position servo at rtol %g: energy balance residual", b[2]),
          math.abs(b[1]), math.max(1e-6, b[2]))
  end
  t:truth("BENCH-BODE", "the sine dwell computed every frequency", bode.failed == nil or #bode.failed == 0)
  t:truth("BENCH-LIN", "the linearisation has its modes", #lin.eigen == #lin.states)
  local a, b = sweeps[1], sweeps[2]
  local same = a.failed == 0 and b.failed == 0 and a.id == b.id
  for i = 1, nsweep do
    same = same and a.runs[i].outputs.x_end == b.runs[i].outputs.x_end and a.runs[i].outputs.i_peak == b.runs[i].outputs.i_peak
  end
  t:truth("BENCH-SWEEP", "the sweep ran every run, the same on all cores as in one process", same)
end)
