-- nul_fluid_key.lua -- a parameter name with a NUL: C would read "density"
-- expect: exit 2
-- stderr: "NUL" "fluid"
-- nostdout: "built"
local eha = require "ehalab"
local f = eha.fluid { ["density\0x"] = 850 }
print("built")
