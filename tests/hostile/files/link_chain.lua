-- link_chain.lua -- a chain of links (out/a -> b -> ../outside): refused at the first
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "'a' is a symbolic link"
-- setup: ln -s b out/a && ln -s ../outside out/b
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "a/x.txt", "x")
