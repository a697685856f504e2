-- plot_channel_nul.lua -- a channel name with a NUL: C would plot "x"
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x\0junk", output = "p.png" }
