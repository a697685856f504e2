-- time_tostring_loop.lua -- a __tostring that loops, called by print, is stopped
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
-- nostdout: "escaped"
print(setmetatable({}, { __tostring = function() while true do end end }))
print("escaped")
