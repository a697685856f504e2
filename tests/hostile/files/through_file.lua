-- through_file.lua -- a path through an existing file
-- expect: exit 0
-- stdout: "result " "f.txt"
-- nostdout: "result out"
local eha = require "ehalab"
eha.write_text("f.txt", "file")
local ok, a, b = pcall(eha.write_text, "f.txt/x.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
