-- plausible_temperature_bare.lua -- a fluid temperature of 40: a bare number is SI, 40 K (and outside the viscosity law)
-- expect: exit 0 2
-- stderr: "warning" "temperature" "plausible"
local eha = require "ehalab"
local f = eha.fluid { temperature = 40 }
