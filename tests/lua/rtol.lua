-- Issue 14, goal 3: a looser tolerance is never slower.  Every example's
-- 10 s closed-loop step (the cases of examples/bench.lua) and the benchmark
-- model's 3 s run (examples/position_servo.lua) at rtol 1e-6, 1e-4 and
-- 1e-3: the step count must fall as rtol rises.  The time limit of each run
-- only catches a stall (the issue saw 140k steps for 0.2 s of the benchmark
-- at 1e-4): 60 s, where a run takes well under 1 s; tests/rtol.t also runs
-- the file under --time-limit.  RHS calls and wall time are printed, not
-- asserted (a Newton iteration at a loose tolerance may take more RHS calls
-- per step, and the machine is shared).
local test = require "ehalab.test"

local cases = {
  { "EHA study 20 kN", function() return require "eha_study_20kN" end, "50 mm" },
  { "Frischemeier EHA-SM", function() return (require "frischemeier_eha_sm").actuator end, "12.5 mm" },
  { "Frischemeier EHA-SP", function() return (require "frischemeier_eha_sp").actuator end, "12.5 mm" },
  { "Yang 2024 EHA", function() return (require "yang2024_eha").actuator end, "15 mm" },
  { "Yang 2024 CVA", function() return (require "yang2024_cva").actuator end, "15 mm" },
  { "position servo (issue 14)", function() return require "position_servo" end },
}
local RTOLS = { 1e-6, 1e-4, 1e-3 }

test.procedure("Looser tolerances take fewer steps (issue 14, goal 3)", function(t)
  for i, c in ipairs(cases) do
    local m = c[2]()
    local steps, line = {}, {}
    for j, rt in ipairs(RTOLS) do
      local r, msg
      if c[3] then r, msg = m:step { to = c[3], duration = "10 s", rtol = rt }
      else r, msg = m.run { rtol = rt } end
      t:truth(string.format("RTOL-%d-RUN-%d", i, j), string.format("%s at rtol %g ran", c[1], rt), r ~= nil, msg)
      if not r then break end
      t:max(string.format("RTOL-%d-TIME-%d", i, j), string.format("%s at rtol %g: no stall (wall time, s)", c[1], rt),
            r.stats.wall_time, 60)
      -- fewer steps must not come from a wrong run (the benchmark at 1e-4 once ran into its end
      -- stop in 932 steps): each ends at its command, the benchmark's limit cycle about 0.7 m
      local x_end, target, band
      if c[3] then x_end, target, band = r:final("x"), r:final("x_ref"), 0.02 * r:final("x_ref")
      else x_end, target, band = select(3, m.cycle(r, 2, 3)), 0.7, 0.005 end
      t:near(string.format("RTOL-%d-END-%d", i, j), string.format("%s at rtol %g ends at its command (m)", c[1], rt),
             x_end, target, band)
      steps[j] = r.stats.steps
      line[j] = string.format("rtol %g: %d steps, %d RHS, %.1f ms", rt, r.stats.steps, r.stats.rhs_calls,
                              r.stats.wall_time * 1e3)
      if j > 1 then
        t:truth(string.format("RTOL-%d-FEWER-%d", i, j), string.format("%s: fewer steps at rtol %g than at %g (%d < %d)",
                c[1], rt, RTOLS[j - 1], steps[j], steps[j - 1]), steps[j] < steps[j - 1])
      end
    end
    print(c[1] .. ": " .. table.concat(line, "; "))
  end
end)
