-- c_sample_rate_budget.lua -- control.lua at 1 MHz for 10 s: its C lists count against --memory-limit
-- args: --memory-limit 64
-- expect: exit 2
-- stderr: "would pass --memory-limit 64 MiB"
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1e6 Hz",
  flow_gain = "5.33e-3 m2/s", law = function(t, m) return 0 end } } }
print(act:step { to = "1 mm", duration = "10 s" })
