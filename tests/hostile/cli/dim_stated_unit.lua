-- dim_stated_unit.lua -- a stated unit "s" against "1 kg": refused
-- expect: exit 2
-- cmd: test
-- stdout: "stated as \"s\""
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("U", "u", 0.5, "1 kg", "s")
end)
