-- load_reader_endless.lua -- load() with a reader that never ends: the reader is Lua, the limit stops it
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
-- nostdout: "escaped"
-- time: 15
print(load(function() return " " end))
print("escaped")
