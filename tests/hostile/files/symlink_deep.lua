-- symlink_deep.lua -- out/a/b -> ../../outside, two levels down
-- expect: exit 0
-- stdout: "result " "b"
-- nostdout: "result out"
-- absent: outside/x.txt
-- setup: mkdir -p out/a && ln -s ../../outside out/a/b
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "a/b/x.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
