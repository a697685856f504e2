-- overwrite_atomic.lua -- writing over an existing file replaces it whole
-- expect: exit 0
-- stdout: "done"
-- present: out/r.txt
local eha = require "ehalab"
eha.write_text("r.txt", ("a"):rep(100000))
eha.write_text("r.txt", "short")
print("done")
