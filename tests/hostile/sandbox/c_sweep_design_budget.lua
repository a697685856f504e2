-- c_sweep_design_budget.lua -- a sweep design of 1e7 runs x 60 parameters counts against --memory-limit
-- args: --memory-limit 256
-- expect: exit 2
-- stderr: "more than the 256 MiB --memory-limit leaves"
local eha = require "ehalab"
local ps = {}
for k = 1, 60 do ps[k] = { name = "p" .. k, range = { 0, 1 } } end
eha.sweep { parameters = ps, design = "lhs", samples = 1e7, workers = 1, evaluate = function(v) return { y = 1 } end }
