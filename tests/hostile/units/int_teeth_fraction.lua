-- int_teeth_fraction.lua -- a gear with 10.5 teeth
-- expect: exit 2
-- stderr: "teeth" "integer"
local eha = require "ehalab"
local p = eha.pump.gear { displacement = "1 cm3/rev", width = "10 mm", module = "2 mm", teeth = 10.5 }
