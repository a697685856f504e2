-- meta_index_bode.lua -- bode options through __index
-- expect: exit 2
-- stderr: "metatable" "bode"
local eha = require "ehalab"
local act = require "act" ()
local b = act:bode(setmetatable({ frequencies = { 1 } }, { __index = { amplitude = "2 %" } }))
