-- json_function.lua -- write_json of a function value
-- expect: exit 2
-- stderr: "write_json"
-- absent: out/f.json
local eha = require "ehalab"
eha.write_json("f.json", { f = print })
