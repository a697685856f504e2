-- plausible_bulk_mpa.lua -- a bulk modulus in MPa meant as GPa: valid, but warned about
-- expect: exit 0
-- stderr: "warning" "bulk_modulus" "plausible range"
-- stdout: "built"
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = "1.3 MPa" }
print("built")
