-- subnormal_option_string.lua -- a subnormal duration given with a unit
-- expect: exit 2
-- stderr: "subnormal"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "1e-312 s" }
