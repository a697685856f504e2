-- json_nan.lua -- write_json of a NaN writes null (documented: JSON has no NaN)
-- expect: exit 0
-- stdout: "wrote out/n.json"
-- present: out/n.json
local eha = require "ehalab"
print("wrote", eha.write_json("n.json", { x = 0/0, y = -1/0 }))
