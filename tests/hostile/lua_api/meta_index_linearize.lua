-- meta_index_linearize.lua -- linearize options through __index
-- expect: exit 2
-- stderr: "metatable" "linearize"
local eha = require "ehalab"
local act = require "act" ()
local l = act:linearize(setmetatable({}, { __index = { mode = "open" } }))
