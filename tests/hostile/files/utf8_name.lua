-- utf8_name.lua -- a UTF-8 name is a name like any other
-- expect: exit 0
-- stdout: "wrote"
-- present: out/résumé.txt
local eha = require "ehalab"
print("wrote", eha.write_text("r\u{e9}sum\u{e9}.txt", "x"))
