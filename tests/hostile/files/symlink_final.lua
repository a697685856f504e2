-- symlink_final.lua -- out/l.txt -> ../outside/t.txt: the write replaces the link, the target is not touched
-- expect: exit 0 2
-- absent: outside/t.txt
-- setup: ln -s ../outside/t.txt out/l.txt
local eha = require "ehalab"
print("wrote", eha.write_text("l.txt", "new"))
