-- dim_plain_number.lua -- a computed value (plain number) against "1 s": accepted, its dimension is unknown
-- expect: exit 0
-- cmd: test
-- stdout: "ok 1 - P: p: 0.25 s"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("P", "p", 0.25, "1 s")
end)
