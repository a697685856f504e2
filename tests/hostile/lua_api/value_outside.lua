-- value_outside.lua -- r:value at t = -1 s names the run interval
-- expect: exit 2
-- stderr: "outside the run"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:value("x", -1)
