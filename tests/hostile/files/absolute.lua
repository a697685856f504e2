-- absolute.lua -- an absolute path outside --out
-- expect: exit 0
-- stdout: "result " "ehalab-hostile-abs.txt"
-- nostdout: "result out"
-- absent: /tmp/ehalab-hostile-abs.txt
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "/tmp/ehalab-hostile-abs.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
