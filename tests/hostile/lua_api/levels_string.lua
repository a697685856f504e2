-- levels_string.lua -- velocity_step levels with a unit
-- expect: exit 2
-- stderr: "levels[1]" "plain number"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local r = act:velocity_step { to = "10 mm/s", levels = { "10 %", 0.9 } }
