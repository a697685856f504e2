-- rtol_nan.lua -- rtol = NaN is refused
-- expect: exit 2
-- stderr: "rtol"
local eha = require "ehalab"
local act = require "act" ()
act:step { to = "1 mm", duration = "0.05 s", rtol = 0/0 }
