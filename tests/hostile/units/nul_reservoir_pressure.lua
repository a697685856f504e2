-- nul_reservoir_pressure.lua -- a NUL after a pressure: C would read "2 bar" and drop the rest
-- expect: exit 2
-- stderr: "NUL" "reservoir" "pressure"
-- nostdout: "built"
local eha = require "ehalab"
local r = eha.reservoir { pressure = "2 bar\0 and more" }
print("built")
