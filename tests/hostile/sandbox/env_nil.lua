-- env_nil.lua -- _ENV = nil then a global access: an error at the line
-- expect: exit 2
-- stderr: "ehalab: env_nil.lua:5:"
local eha = require "ehalab"
local function f() local _ENV = nil; return x end
f()
