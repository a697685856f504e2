-- test_limit_wrong_dim.lua -- t:max with a limit of the wrong dimension must not pass as "0.46 kg" (issue 12)
-- expect: exit 1 2
-- cmd: test
-- stdout: "not ok 1"
local eha = require "ehalab"
local act = require "act" ()
local test = require "ehalab.test"
test.procedure("dims", function(t)
  local r = act:step { to = "1 mm", duration = "0.6 s", settling = 0.02 }
  t:max("D", "settling", r.metrics.settling_time, "1 kg")
end)
