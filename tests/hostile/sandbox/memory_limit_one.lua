-- memory_limit_one.lua -- --memory-limit 1 (MiB): a 4 MB string is refused with a clear message
-- expect: exit 2
-- args: --memory-limit 1
-- stderr: "memory"
-- nostdout: "ran"
local eha = require "ehalab"
local s = ("x"):rep(4e6)
print("ran", #s)
