-- Benchmark: the 10 s, 0.05 m step of the EHA study actuator (make bench).
-- Wall time of the simulation alone (r.stats.wall_time: CVODE, the model,
-- sampling and the power ledger; not Lua or start-up), first run and the
-- minimum and median of 20 runs, with the solver's work counts.
local eha = require "ehalab"
local act = require "eha_study_20kN"

local runs, times = 20, {}
local first
for i = 1, runs do
  local r = assert(act:step { to = "50 mm", duration = "10 s" })
  times[i] = r.stats.wall_time
  first = first or r
end
table.sort(times)
local s = first.stats
print(string.format("bench: EHA study 20 kN FPVS, 10 s, 0.05 m step (%d samples at 1 ms)", s.samples))
print(string.format("  wall time      first %.2f ms, min %.2f ms, median %.2f ms (of %d runs)",
  first.stats.wall_time * 1e3, times[1] * 1e3, times[runs // 2] * 1e3, runs))
print(string.format("  solver work    %d steps, %d RHS calls, %d Jacobians, %d error-test failures, %d events",
  s.steps, s.rhs_calls, s.jac_evals, s.err_test_fails, s.events))
print(string.format("  energy balance residual %.2g of the input energy", first.balance.relative))
