-- no_os_execute.lua -- os.execute is removed; reading it names it
-- expect: exit 2
-- stderr: "os.execute"
-- nostdout: "got"
local eha = require "ehalab"
local f = os.execute
print("got", f)
