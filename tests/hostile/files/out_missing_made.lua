-- out_missing_made.lua -- --out naming a folder that does not exist yet
-- expect: exit 0
-- args: --out new/deep
-- stdout: "wrote"
-- present: new new/deep new/deep/x.txt
local eha = require "ehalab"
print("wrote", eha.write_text("x.txt", "x"))
