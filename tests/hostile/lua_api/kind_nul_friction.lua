-- kind_nul_friction.lua -- a friction kind with a NUL
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm2", stroke = "0.1 m", line_volume = "1e-3 m3", friction = { kind = "friction.coulomb\0", coulomb = 1, breakaway = 1 } }
