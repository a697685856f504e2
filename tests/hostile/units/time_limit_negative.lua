-- time_limit_negative.lua -- --time-limit -1 is refused
-- expect: exit 2
-- args: --time-limit -1
-- stderr: "time-limit"
-- nostdout: "ran"
local eha = require "ehalab"
print("ran")
