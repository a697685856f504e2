-- link_loop.lua -- a link that points at itself as a folder: refused, not an ELOOP surprise
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "'loop' is a symbolic link"
-- setup: ln -s loop out/loop
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "loop/x.txt", "x")
