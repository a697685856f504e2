-- json_bad_utf8.lua -- write_json of a string that is not UTF-8 (JSON text is UTF-8)
-- expect: exit 2
-- stderr: "UTF-8"
-- absent: out/u.json
local eha = require "ehalab"
eha.write_json("u.json", { s = "caf\255" })
