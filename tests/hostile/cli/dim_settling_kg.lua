-- dim_settling_kg.lua -- t:max(id, what, m.settling_time, "1 kg"): refused, not passed as 0.46 kg
-- expect: exit 2
-- cmd: test
-- stdout: "not ok 1 - procedure"
-- stdout: "is in kg, but the value is in s (metrics.settling_time)"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("D", "settling", m.settling_time, "1 kg")
end)
