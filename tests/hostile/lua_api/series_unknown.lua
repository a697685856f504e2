-- series_unknown.lua -- r:series of an unknown channel names the known ones
-- expect: exit 2
-- stderr: "preasure" "channels"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:series("preasure")
