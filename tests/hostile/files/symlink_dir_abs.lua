-- symlink_dir_abs.lua -- out/d -> /tmp (absolute link)
-- expect: exit 0
-- stdout: "result " "d"
-- nostdout: "result out"
-- absent: /tmp/ehalab-hostile-link.txt
-- setup: ln -s /tmp out/d
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "d/ehalab-hostile-link.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
