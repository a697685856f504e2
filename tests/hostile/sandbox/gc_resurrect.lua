-- gc_resurrect.lua -- a finalizer that resurrects its object and sets a new finalizer, forever: ends at exit, no hang
-- expect: exit 0 2
-- args: --time-limit 1
-- stdout: "done"
-- time: 30
local eha = require "ehalab"
local function mk() setmetatable({}, { __gc = function(o) KEEP = o; mk() end }) end
mk()
print("done")
