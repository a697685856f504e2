-- time_close_loop.lua -- a __close handler that loops is Lua: stopped by the hook
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
-- nostdout: "escaped"
do
  local x <close> = setmetatable({}, { __close = function() while true do end end })
end
print("escaped")
