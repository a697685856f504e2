-- json_dotdot.lua -- write_json to ../j.json
-- expect: exit 2
-- stderr: "j.json"
-- absent: j.json
local eha = require "ehalab"
eha.write_json("../j.json", { 1 })
