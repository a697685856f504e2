-- plausible_density_gcm3.lua -- a density of 0.85 (g/cm^3 typed as SI)
-- expect: exit 0
-- stderr: "warning" "density" "plausible"
local eha = require "ehalab"
local f = eha.fluid { density = 0.85 }
