-- time_xpcall_handler_loop.lua -- a message handler that loops is stopped too
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
-- nostdout: "escaped"
print(xpcall(function() error("x") end, function(e) while true do end end))
print("escaped")
