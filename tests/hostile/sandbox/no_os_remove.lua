-- no_os_remove.lua -- os.remove is removed; reading it names it
-- expect: exit 2
-- stderr: "os.remove"
-- nostdout: "got"
local eha = require "ehalab"
local f = os.remove
print("got", f)
