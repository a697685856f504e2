-- no_os_exit.lua -- os.exit is removed; reading it names it
-- expect: exit 2
-- stderr: "os.exit"
-- nostdout: "got"
local eha = require "ehalab"
local f = os.exit
print("got", f)
