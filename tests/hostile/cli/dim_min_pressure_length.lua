-- dim_min_pressure_length.lua -- r:min("p_A") against "1 mm": refused
-- expect: exit 2
-- cmd: test
-- stdout: "is in m, but the value is in Pa"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:min("P", "p", r:max("p_A"), "1 mm")
end)
