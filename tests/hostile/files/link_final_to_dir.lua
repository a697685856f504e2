-- link_final_to_dir.lua -- the file's own name is a link to a folder outside: the link is replaced by the file
-- expect: exit 0
-- stdout: "result out/d"
-- setup: ln -s ../outside out/d
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "d", "x")
