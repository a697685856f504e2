-- time_gsub_repl_loop.lua -- a gsub replacement function that loops is Lua: stopped by the hook
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
-- nostdout: "escaped"
print(("abc"):gsub(".", function(c) while true do end end))
print("escaped")
