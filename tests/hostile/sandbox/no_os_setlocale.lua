-- no_os_setlocale.lua -- os.setlocale is removed; reading it names it
-- expect: exit 2
-- stderr: "os.setlocale"
-- nostdout: "got"
local eha = require "ehalab"
local f = os.setlocale
print("got", f)
