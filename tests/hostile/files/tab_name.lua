-- tab_name.lua -- a tab in a file name
-- expect: exit 0
-- stdout: "result " "control character"
-- nostdout: "result out"
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "a\tb.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
