-- json_deep.lua -- write_json of a 100000-deep nested table: an error or a file, no C stack overflow
-- expect: exit 0
-- stdout: "result"
local eha = require "ehalab"
local t = {}
local c = t
for i = 1, 100000 do c.n = {}; c = c.n end
print("result", pcall(eha.write_json, "d.json", t))
