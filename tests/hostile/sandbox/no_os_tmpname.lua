-- no_os_tmpname.lua -- os.tmpname is removed; reading it names it
-- expect: exit 2
-- stderr: "os.tmpname"
-- nostdout: "got"
local eha = require "ehalab"
local f = os.tmpname
print("got", f)
