-- long_component.lua -- a 300-byte name component
-- expect: exit 0
-- stdout: "result " "255"
-- nostdout: "result out"
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, ("n"):rep(300) .. ".txt", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
