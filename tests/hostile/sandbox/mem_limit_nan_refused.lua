-- mem_limit_nan_refused.lua -- --memory-limit nan
-- args: --memory-limit nan
-- expect: exit 2
-- stderr: "got 'nan'"
print("ran")
