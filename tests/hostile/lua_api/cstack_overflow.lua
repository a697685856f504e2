-- cstack_overflow.lua -- recursion through C (string.gsub callbacks) ends with a message
-- expect: exit 2
-- stderr: "stack overflow"
local eha = require "ehalab"
local function f(s) return (s:gsub(".", f)) end
f("ab")
