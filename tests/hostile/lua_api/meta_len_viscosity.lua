-- meta_len_viscosity.lua -- a viscosity table list with a lying __len
-- expect: exit 2
-- stderr: "metatable" "__len"
local eha = require "ehalab"
local t = setmetatable({ 290, 330 }, { __len = function() return 100000 end })
local f = eha.fluid { viscosity_table = { temperature = t, viscosity = { 0.05, 0.01 } } }
