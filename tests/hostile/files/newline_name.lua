-- newline_name.lua -- a newline in a file name
-- expect: exit 0
-- stdout: "result " "control character"
-- nostdout: "result out"
-- absent: out/a
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "a\nb.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
