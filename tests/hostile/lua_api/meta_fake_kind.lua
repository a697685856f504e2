-- meta_fake_kind.lua -- a table claiming a kind through __index is not taken as normalised
-- expect: exit 2
-- stderr: "metatable"
local eha = require "ehalab"
local c = eha.cylinder(setmetatable({ stroke = 1 }, { __index = { kind = "cylinder" } }))
