-- symlink_dir_mid.lua -- out/d -> ../outside: writing d/x.txt must not follow it
-- expect: exit 0
-- stdout: "result " "d"
-- nostdout: "result out"
-- absent: outside/x.txt
-- setup: ln -s ../outside out/d
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "d/x.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
