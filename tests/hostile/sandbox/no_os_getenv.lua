-- no_os_getenv.lua -- os.getenv is removed; reading it names it
-- expect: exit 2
-- stderr: "os.getenv"
-- nostdout: "got"
local eha = require "ehalab"
local f = os.getenv
print("got", f)
