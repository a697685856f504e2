-- esc_name.lua -- an escape sequence in a file name (terminal injection in listings)
-- expect: exit 0
-- stdout: "result " "control character"
-- nostdout: "result out"
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "\27[31mred.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
