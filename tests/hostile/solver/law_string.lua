-- law_string.lua -- a control.lua law that returns a string
-- expect: exit 0 1 2
-- stderr: "finite"
-- nostdout: "result true"
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1 kHz", flow_gain = "5.33e-3 m2/s", law = function(t, m) return "5 V" end } } }
local r, e = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r and r.ok, e)
