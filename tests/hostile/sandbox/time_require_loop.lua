-- time_require_loop.lua -- a module that loops while it loads is stopped
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
-- setup: printf 'while true do end\n' > loopmod.lua
require "loopmod"
print("escaped")
