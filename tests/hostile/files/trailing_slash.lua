-- trailing_slash.lua -- "d/" names a folder, not a file
-- expect: exit 0
-- stdout: "result " "folder"
-- nostdout: "result out"
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "d/", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
