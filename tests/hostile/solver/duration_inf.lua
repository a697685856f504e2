-- duration_inf.lua -- duration = math.huge
-- expect: exit 2
-- stderr: "duration"
local eha = require "ehalab"
local act = require "act" ()
act:step { to = "1 mm", duration = math.huge }
