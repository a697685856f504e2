-- no_io.lua -- io is not in the sandbox; reading it names it
-- expect: exit 2
-- stderr: "io is not available" "--trust"
-- nostdout: "got"
local eha = require "ehalab"
local x = io
print("got", x)
