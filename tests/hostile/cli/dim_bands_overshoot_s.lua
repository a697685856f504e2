-- dim_bands_overshoot_s.lua -- step_bands with overshoot = "5 s": refused
-- expect: exit 2
-- cmd: test
-- stdout: "overshoot = \"5 s\" is in s"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:step_bands(act, { id = "B", shares = { 0.05 }, limits = { overshoot = "5 s" } })
end)
