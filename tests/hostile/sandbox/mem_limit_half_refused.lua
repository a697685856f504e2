-- mem_limit_half_refused.lua -- --memory-limit 0.5: below what a state needs
-- args: --memory-limit 0.5
-- expect: exit 2
-- stderr: "between 1 and 1048576"
-- nostdout: "ran"
print("ran")
