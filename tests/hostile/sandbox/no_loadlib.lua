-- no_loadlib.lua -- package.loadlib is removed
-- expect: exit 2
-- stderr: "package.loadlib"
-- nostdout: "got"
local eha = require "ehalab"
local f = package.loadlib
print("got", f)
