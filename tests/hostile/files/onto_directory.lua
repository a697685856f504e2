-- onto_directory.lua -- a name that is an existing folder: refused, the folder kept
-- expect: exit 0
-- stdout: "result " "d"
-- nostdout: "result out"
-- present: out/d/keep
-- setup: mkdir -p out/d && touch out/d/keep
local eha = require "ehalab"
local ok, a, b = pcall(eha.write_text, "d", "hostile")
print("result", tostring(ok and a), tostring(ok and b or a))
