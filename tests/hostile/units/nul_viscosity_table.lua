-- nul_viscosity_table.lua -- a NUL in a viscosity table temperature
-- expect: exit 2
-- stderr: "NUL" "viscosity_table"
local eha = require "ehalab"
local f = eha.fluid { viscosity_table = { temperature = { "290 K\0", "330 K" }, viscosity = { 0.05, 0.01 } } }
