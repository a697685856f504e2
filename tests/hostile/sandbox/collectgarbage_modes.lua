-- collectgarbage_modes.lua -- collectgarbage with odd options
-- expect: exit 0
-- stdout: "gc true false"
local eha = require "ehalab"
print("gc", collectgarbage("count") > 0, pcall(collectgarbage, "nonsense"))
