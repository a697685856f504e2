-- run_in_law.lua -- act:run inside a control.lua law must be refused (issue 12)
-- expect: exit 2
-- stderr: "run"
-- nostdout: "ran"
local eha = require "ehalab"
local inner
local act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1 kHz", flow_gain = "5.33e-3 m2/s", law = function(t, m)
  if not inner then inner = true; OUTER:run { duration = "0.01 s", command = 0 } end
  return 0
end } } }
OUTER = act
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("ran")
