-- nan_string.lua -- "nan Pa" as a pressure
-- expect: exit 2
-- stderr: "finite"
local eha = require "ehalab"
local r = eha.reservoir { pressure = "nan Pa" }
