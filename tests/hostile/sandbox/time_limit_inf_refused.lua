-- time_limit_inf_refused.lua -- --time-limit inf
-- args: --time-limit inf
-- expect: exit 2
-- stderr: "got 'inf'"
print("ran")
