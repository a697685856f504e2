-- require_fifo.lua -- require of a module that is a FIFO: refused at once, not waited on (opening it would block in C)
-- expect: exit 2
-- args: --time-limit 1
-- stderr: "not a regular file" "m.lua"
-- nostdout: "loaded"
-- setup: mkfifo m.lua
-- time: 30
require "m"
print("loaded")
