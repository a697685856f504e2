-- meta_index_fluid.lua -- fluid parameters supplied through __index
-- expect: exit 2
-- stderr: "metatable" "__index"
-- nostdout: "built"
local eha = require "ehalab"
local f = eha.fluid(setmetatable({}, { __index = { bulk_modulus = "1.3 GPa", colour = "red" } }))
print("built")
