-- channel_number.lua -- a channel named by a number
-- expect: exit 2
-- stderr: "channel" "string"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:final(42)
