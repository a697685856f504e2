-- symlink_dotdot_target.lua -- out/up -> .. : writing up/x.txt would land in the case folder
-- expect: exit 0
-- stdout: "result " "up"
-- nostdout: "result out"
-- absent: x.txt
-- setup: ln -s .. out/up
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "up/x.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
