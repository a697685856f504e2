-- meta_index_sweep.lua -- sweep options through __index
-- expect: exit 2
-- stderr: "metatable" "sweep"
local eha = require "ehalab"
local s = eha.sweep(setmetatable({ samples = 2 }, { __index = { parameters = {} } }))
