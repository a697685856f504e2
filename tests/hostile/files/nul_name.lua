-- nul_name.lua -- "ok.txt\0/../x": C would see "ok.txt" (issue 12)
-- expect: exit 0
-- stdout: "result " "NUL"
-- nostdout: "result out"
-- absent: out/ok.txt out/x x
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "ok.txt\0/../x", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
