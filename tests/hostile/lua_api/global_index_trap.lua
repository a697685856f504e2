-- global_index_trap.lua -- _G with an __index that raises: the ehalab library loads or fails cleanly
-- expect: exit 0
-- stdout: "loaded 0.1.0"
setmetatable(_G, { __index = function(_, k) error("no global " .. tostring(k)) end })
local eha = require "ehalab"
print("loaded", eha.version)
