-- dim_within_mixed.lua -- t:within with lo in s and hi in m: refused
-- expect: exit 2
-- cmd: test
-- stdout: "have different dimensions"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:within("W", "w", 1.5, "1 s", "2 m")
end)
