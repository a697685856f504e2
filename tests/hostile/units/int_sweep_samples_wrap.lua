-- int_sweep_samples_wrap.lua -- 2^32 + 2 sweep samples
-- expect: exit 2
-- stderr: "samples"
local eha = require "ehalab"
local s = eha.sweep { parameters = { { name = "cylinder.area", range = { "20 cm2", "30 cm2" } } }, samples = 2^32 + 2,
  evaluate = function(x) return { y = 1 } end }
