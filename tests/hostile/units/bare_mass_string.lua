-- bare_mass_string.lua -- mass = "50": a bare number is SI (it was refused as dimensionless)
-- expect: exit 0
-- stdout: "50.0"
local eha = require "ehalab"
local l = eha.load { mass = "50" }
print(l.mass)
