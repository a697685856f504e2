-- no_dofile.lua -- dofile is not in the sandbox; reading it names it
-- expect: exit 2
-- stderr: "dofile is not available" "--trust"
-- nostdout: "got"
local eha = require "ehalab"
local x = dofile
print("got", x)
