-- json_bad_utf8_key.lua -- write_json of a key that is not UTF-8
-- expect: exit 2
-- stderr: "UTF-8"
-- absent: out/k.json
local eha = require "ehalab"
eha.write_json("k.json", { ["k\195"] = 1 })
