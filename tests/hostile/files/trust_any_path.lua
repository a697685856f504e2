-- trust_any_path.lua -- with --trust a path outside --out is allowed (documented)
-- expect: exit 0
-- args: --trust
-- stdout: "wrote"
-- present: t.txt
local eha = require "ehalab"
print("wrote", eha.write_text("../t.txt", "x"))
