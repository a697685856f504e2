-- no_os_rename.lua -- os.rename is removed; reading it names it
-- expect: exit 2
-- stderr: "os.rename"
-- nostdout: "got"
local eha = require "ehalab"
local f = os.rename
print("got", f)
