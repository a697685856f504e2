-- harmonic_zero.lua -- r:harmonic at 0 Hz is refused with the range
-- expect: exit 2
-- stderr: "harmonic" "> 0"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:harmonic("x", 0)
