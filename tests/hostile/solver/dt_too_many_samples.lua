-- dt_too_many_samples.lua -- dt = 1e-9 s over 1 s: too many samples, refused before allocating
-- expect: exit 2
-- stderr: "samples"
local eha = require "ehalab"
local act = require "act" ()
act:step { to = "1 mm", duration = "1 s", dt = 1e-9 }
