-- gc_error_test_mode.lua -- under ehalab test a finalizer's error is a not-ok line
-- cmd: test
-- expect: exit 2
-- stdout: "not ok" "the script failed"
-- stderr: "error in __gc"
local test = require "ehalab.test"
test.procedure("p", function(t) t:near("X", "x", 1, 1, 0.1) end)
keep = setmetatable({}, { __gc = function() error("late") end })
