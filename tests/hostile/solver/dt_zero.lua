-- dt_zero.lua -- dt = 0 is refused
-- expect: exit 2
-- stderr: "dt"
local eha = require "ehalab"
local act = require "act" ()
act:step { to = "1 mm", duration = "0.05 s", dt = 0 }
