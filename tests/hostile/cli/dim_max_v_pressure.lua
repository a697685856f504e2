-- dim_max_v_pressure.lua -- r:max("v") against "1 MPa": refused
-- expect: exit 2
-- cmd: test
-- stdout: "but the value is in m/s"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("V", "v", r:max("v"), "1 MPa")
end)
