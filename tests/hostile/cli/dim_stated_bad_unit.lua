-- dim_stated_bad_unit.lua -- a stated unit that is no unit: refused with the parser's message
-- expect: exit 2
-- cmd: test
-- stdout: "the value's unit \"furlongs\""
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:max("U", "u", 0.5, "1 s", "furlongs")
end)
