-- long_path.lua -- a 5000-byte path of short folders
-- expect: exit 0
-- stdout: "result " "too long"
-- nostdout: "result out"
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, ("d/"):rep(2500) .. "x.txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
