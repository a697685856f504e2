-- out_is_file.lua -- --out names a regular file
-- expect: exit 2
-- args: --out f
-- stderr: "f"
-- nostdout: "wrote"
-- present: f
-- setup: touch f
local eha = require "ehalab"
print("wrote", eha.write_text("x.txt", "x"))
