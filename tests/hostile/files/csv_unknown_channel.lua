-- csv_unknown_channel.lua -- r:write_csv with an unknown channel name
-- expect: exit 2
-- stderr: "nope"
-- absent: out/r.csv
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
r:write_csv("r.csv", { "nope" })
