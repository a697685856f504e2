-- dim_near_mixed.lua -- t:near with target in mm and tolerance in s: refused
-- expect: exit 2
-- cmd: test
-- stdout: "have different dimensions"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:near("N", "n", 1e-3, "1 mm", "1 s")
end)
