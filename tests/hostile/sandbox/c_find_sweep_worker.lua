-- c_find_sweep_worker.lua -- a sweep worker stuck in C is killed by its parent at the limit
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "during a sweep"
-- time: 15
local eha = require "ehalab"
eha.sweep { parameters = { { name = "x", values = { 1, 2, 3 } } }, design = "list", workers = 2,
  evaluate = function(v) string.find(("a"):rep(60), ("a-"):rep(12) .. "b"); return { y = 1 } end }
