-- dim_peak_time_length.lua -- m.peak_time against "5 m": refused
-- expect: exit 2
-- cmd: test
-- stdout: "is in m, but the value is in s (metrics.peak_time)"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("O", "o", m.peak_time, "5 m")
end)
