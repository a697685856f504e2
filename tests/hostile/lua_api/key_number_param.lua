-- key_number_param.lua -- a positional value among parameters
-- expect: exit 2
-- stderr: "named"
local eha = require "ehalab"
local c = eha.cylinder { 5, area = "23 cm2", stroke = "0.1 m" }
