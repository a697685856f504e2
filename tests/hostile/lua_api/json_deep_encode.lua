-- json_deep_encode.lua -- eha.json_encode of a 300-deep table: refused with the path
-- expect: exit 2
-- stderr: "json_encode" "[1][1]"
local eha = require "ehalab"
local d = {}
local c = d
for i = 1, 300 do c[1] = {} c = c[1] end
print(eha.json_encode(d))
