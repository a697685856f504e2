-- link_inside_target.lua -- out/alias -> real (a folder under --out): refused in the sandbox
-- expect: exit 0
-- stdout: "'alias' is a symbolic link"
-- absent: out/real/x.txt
-- setup: mkdir out/real && ln -s real out/alias
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "alias/x.txt", "x")
