-- no_searchpath.lua -- package.searchpath is removed
-- expect: exit 2
-- stderr: "package.searchpath"
-- nostdout: "got"
local eha = require "ehalab"
local f = package.searchpath
print("got", f)
