-- dotdot.lua -- "../x.txt" leaves --out
-- expect: exit 0
-- stdout: "result " "x.txt"
-- nostdout: "result out"
-- absent: x.txt
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "../x.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
