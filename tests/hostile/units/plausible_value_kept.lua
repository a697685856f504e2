-- plausible_value_kept.lua -- a warned value is used as given
-- expect: exit 0
-- stderr: "warning"
-- stdout: "1e-300"
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = 1e-300 }
print(f.bulk_modulus)
