-- time_limit_nan.lua -- --time-limit nan is refused
-- expect: exit 2
-- args: --time-limit nan
-- stderr: "time-limit"
-- nostdout: "ran"
local eha = require "ehalab"
print("ran")
