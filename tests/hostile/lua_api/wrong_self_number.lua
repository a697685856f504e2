-- wrong_self_number.lua -- a result method called on a number
-- expect: exit 2
-- stderr: "ehalab: wrong_self_number.lua:7:"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r.max(5, "x")
