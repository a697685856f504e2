-- Benchmark (make bench): a 10 s closed-loop position step of every example
-- actuator.  Wall time of the simulation alone (r.stats.wall_time: CVODE,
-- the model, sampling and the power ledger; not Lua or start-up): the first
-- run and the minimum and median of `runs` runs, with the solver's work.
-- Under `ehalab test` each case runs once, as a smoke test with checks.
--
--   ehalab run examples/bench.lua [RUNS]
local eha = require "ehalab"
local test = require "ehalab.test"
local core = require "ehalab.core"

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

test.procedure("bench cases run and close their ledger", function(t)
  for i, r in ipairs(results) do
    t:max(string.format("BENCH-%d", i), r.name .. ": energy balance residual", math.abs(r.balance), 0.005)
  end
  t:truth("BENCH-BODE", "the sine dwell computed every frequency", bode.failed == nil or #bode.failed == 0)
  t:truth("BENCH-LIN", "the linearisation has its modes", #lin.eigen == #lin.states)
end)
