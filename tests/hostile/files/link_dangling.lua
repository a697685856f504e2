-- link_dangling.lua -- a dangling link as a folder: refused, its target is not created
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "'d' is a symbolic link"
-- absent: nowhere
-- setup: ln -s ../nowhere out/d
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "d/x.txt", "x")
