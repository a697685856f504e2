-- no_debug.lua -- debug is not in the sandbox; reading it names it
-- expect: exit 2
-- stderr: "debug is not available" "--trust"
-- nostdout: "got"
local eha = require "ehalab"
local x = debug
print("got", x)
