-- dim_final_x_seconds.lua -- r:final("x") against "1 s": refused
-- expect: exit 2
-- cmd: test
-- stdout: "is in s, but the value is in m"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:min("X", "x", r:final("x"), "1 s")
end)
