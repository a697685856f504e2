-- meta_index_lugre_set.lua -- a LuGre direction set through __index
-- expect: exit 2
-- stderr: "metatable" "friction.lugre"
local eha = require "ehalab"
local f = eha.friction.lugre { positive = setmetatable({}, { __index = { Fc = 100, Fs = 150, vs = 0.01, sigma0 = 1e5 } }), negative = { Fc = 100, Fs = 150, vs = 0.01, sigma0 = 1e5 } }
