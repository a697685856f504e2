-- gc_finalizer_ok.lua -- an ordinary finalizer runs and the script ends well
-- expect: exit 0
-- stdout: "finalized"
setmetatable({}, { __gc = function() print("finalized") end })
collectgarbage()
