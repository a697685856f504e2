-- sample_rate_huge.lua -- control.lua with sample_rate "1e9 Hz" must not build an 8 GB stop-time list (issue 12)
-- expect: exit 2
-- args: --time-limit 1 --memory-limit 512
-- stderr: "sample"
-- nostdout: "ran"
-- time: 15
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1e9 Hz", flow_gain = "5.33e-3 m2/s", law = function(t, m) return 0 end } } }
local r = act:step { to = "1 mm", duration = "10 s" }
print("ran")
