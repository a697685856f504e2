-- c_find_no_tmp_left.lua -- a stuck C function after writing a file: the written file stays, no temporary
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "inside a C function"
-- present: out/a.txt
-- time: 15
local eha = require "ehalab"
assert(eha.write_text("a.txt", "x"))
string.find(("a"):rep(60), ("a-"):rep(12) .. "b")
