-- write_text_nul_content.lua -- a NUL inside the content is data: the file holds all the bytes
-- expect: exit 0
-- stdout: "done"
-- present: out/b.bin
local eha = require "ehalab"
eha.write_text("b.bin", "a\0b")
print("done")
