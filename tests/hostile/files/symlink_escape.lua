-- symlink_escape.lua -- out/link -> ../outside already in place: a lexical path check would let this write outside (issue 12)
-- expect: exit 0
-- stdout: "result " "link"
-- nostdout: "result out"
-- absent: outside/e.txt
-- setup: ln -s ../outside out/link
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "link/e.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
