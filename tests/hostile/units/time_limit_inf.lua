-- time_limit_inf.lua -- --time-limit inf is refused (0 means none)
-- expect: exit 2
-- args: --time-limit inf
-- stderr: "time-limit"
-- nostdout: "ran"
local eha = require "ehalab"
print("ran")
