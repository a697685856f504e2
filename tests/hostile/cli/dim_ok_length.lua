-- dim_ok_length.lua -- r:final("x") against "20 mm": the same dimension, checked
-- expect: exit 0
-- cmd: test
-- stdout: "ok 1 - X: x:"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("X", "x", r:final("x"), "20 mm")
end)
