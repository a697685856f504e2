-- mem_limit_tiny_refused.lua -- --memory-limit 1e-9 would round to no limit: refused
-- args: --memory-limit 1e-9
-- expect: exit 2
-- stderr: "--memory-limit needs 0 (no limit) or a number of MiB between 1 and 1048576"
print("ran")
