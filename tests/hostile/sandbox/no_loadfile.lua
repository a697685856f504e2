-- no_loadfile.lua -- loadfile is not in the sandbox; reading it names it
-- expect: exit 2
-- stderr: "loadfile is not available" "--trust"
-- nostdout: "got"
local eha = require "ehalab"
local x = loadfile
print("got", x)
