-- c_find_test_mode.lua -- under ehalab test the stuck C function still gives a not-ok line and the plan
-- cmd: test
-- args: --time-limit 1
-- expect: exit 2
-- stdout: "not ok 1" "1..1" "string.find"
-- time: 15
local test = require "ehalab.test"
test.procedure("p", function(t) string.find(("a"):rep(60), ("a-"):rep(12) .. "b") end)
