-- c_find_sweep_inprocess.lua -- a sweep evaluated in-process (workers = 1) stuck in C: the watchdog
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "inside a C function (string.find)"
-- time: 15
local eha = require "ehalab"
eha.sweep { parameters = { { name = "x", values = { 1, 2 } } }, design = "list", workers = 1,
  evaluate = function(v) string.find(("a"):rep(60), ("a-"):rep(12) .. "b"); return { y = 1 } end }
