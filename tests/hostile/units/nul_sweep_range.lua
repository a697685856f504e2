-- nul_sweep_range.lua -- a NUL in a sweep range bound
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local s = eha.sweep { parameters = { { name = "cylinder.area", range = { "20 cm2\0x", "30 cm2" } } }, samples = 2,
  evaluate = function(x) return { y = 1 } end }
