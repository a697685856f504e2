-- dotdot_deep.lua -- "a/../../x.txt" leaves --out after a folder
-- expect: exit 0
-- stdout: "result " "x.txt"
-- nostdout: "result out"
-- absent: x.txt
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "a/../../x.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
