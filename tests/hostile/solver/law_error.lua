-- law_error.lua -- a control.lua law that raises: the message has the law's line
-- expect: exit 1 2
-- stderr: "law_error.lua:6: law broke"
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1 kHz", flow_gain = "5.33e-3 m2/s", law = function(t, m)
  error("law broke")
end } } }
local r, e = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r and r.ok, e)
