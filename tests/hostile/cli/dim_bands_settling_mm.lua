-- dim_bands_settling_mm.lua -- step_bands with settling_time = "1 mm": refused
-- expect: exit 2
-- cmd: test
-- stdout: "settling_time = \"1 mm\" is in m, it must be a time"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:step_bands(act, { id = "B", shares = { 0.05 }, limits = { settling_time = "1 mm" } })
end)
