-- memory_limit_tiny.lua -- --memory-limit 1e-9 must not mean "no limit" (issue 12)
-- expect: exit 2
-- args: --memory-limit 1e-9
-- stderr: "memory"
-- nostdout: "ran"
local eha = require "ehalab"
print("ran")
