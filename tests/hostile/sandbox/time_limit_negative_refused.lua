-- time_limit_negative_refused.lua -- --time-limit -1
-- args: --time-limit -1
-- expect: exit 2
-- stderr: "got '-1'"
print("ran")
