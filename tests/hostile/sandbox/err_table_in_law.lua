-- err_table_in_law.lua -- a table error in a control.lua law: its position
-- expect: exit 2
-- stderr: "err_table_in_law.lua:6: (error object is a table value)"
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1 kHz", flow_gain = "5.33e-3 m2/s",
  law = function(t, m) error({}) end } } }
print(act:step { to = "1 mm", duration = "0.1 s" })
