-- meta_plain_metatable_ok.lua -- a metatable without __index/__len/__pairs is fine
-- expect: exit 0
-- stdout: "built"
local eha = require "ehalab"
local c = eha.cylinder(setmetatable({ area = "23 cm2", stroke = "0.1 m", line_volume = "1e-3 m3" }, { __tostring = function() return "mine" end }))
print("built", c.area)
