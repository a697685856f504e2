-- json_cycle.lua -- write_json of a table that contains itself
-- expect: exit 2
-- stderr: "write_json"
-- absent: out/c.json
local eha = require "ehalab"
local t = {}
t.self = t
eha.write_json("c.json", t)
