-- many_files.lua -- 2000 files in one run: no descriptor leak
-- expect: exit 0
-- stdout: "done"
-- present: out/m/2000.txt
-- time: 30
local eha = require "ehalab"
for i = 1, 2000 do eha.write_text("m/" .. i .. ".txt", "x") end
print("done")
