-- deep_folders.lua -- missing folders are made below --out
-- expect: exit 0
-- stdout: "wrote"
-- present: out/a/b/c/d.txt
local eha = require "ehalab"
print("wrote", eha.write_text("a/b/c/d.txt", "x"))
