-- dim_stated_display.lua -- a stated unit shows the value in it
-- expect: exit 0
-- cmd: test
-- stdout: "0.5 mm (<= 1 mm)"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("S", "s", 0.0005, "1 mm", "mm")
end)
