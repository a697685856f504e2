-- dot_name.lua -- "." is the --out folder itself
-- expect: exit 0
-- stdout: "result " "folder"
-- nostdout: "result out"
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, ".", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
