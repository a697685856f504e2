-- time_limit_tiny_refused.lua -- --time-limit 1e-9 is refused, not an instant stop or no limit
-- args: --time-limit 1e-9
-- expect: exit 2
-- stderr: "--time-limit needs 0 (no limit) or a number of seconds between 0.001"
print("ran")
