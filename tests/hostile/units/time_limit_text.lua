-- time_limit_text.lua -- --time-limit 5s is refused (a number of seconds)
-- expect: exit 2
-- args: --time-limit 5s
-- stderr: "time-limit"
-- nostdout: "ran"
local eha = require "ehalab"
print("ran")
