-- meta_index_signal.lua -- signal fields through __index
-- expect: exit 2
-- stderr: "metatable" "signal.step"
local eha = require "ehalab"
local s = eha.signal.step(setmetatable({ at = "0.1 s" }, { __index = { to = "1 mm" } }))
