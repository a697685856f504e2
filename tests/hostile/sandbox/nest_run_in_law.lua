-- nest_run_in_law.lua -- act:run inside a control.lua law is refused
-- expect: exit 2
-- stderr: "act:run called inside a running simulation's control.lua law"
local eha = require "ehalab"
local act
act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1 kHz", flow_gain = "5.33e-3 m2/s",
  law = function(t, m) act:run { command = 0.001, duration = "0.01 s" }; return 0 end } } }
print(act:step { to = "1 mm", duration = "0.1 s" })
