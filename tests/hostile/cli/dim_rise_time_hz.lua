-- dim_rise_time_hz.lua -- m.rise_time against "10 Hz": refused
-- expect: exit 2
-- cmd: test
-- stdout: "is in 1/s, but the value is in s"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("R", "r", m.rise_time, "10 Hz")
end)
