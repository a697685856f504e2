-- link_absolute_deep.lua -- out/a/b/c -> an absolute path three folders down: refused
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "'c' is a symbolic link"
-- absent: outside/x.txt
-- setup: mkdir -p out/a/b && ln -s "$PWD/outside" out/a/b/c
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "a/b/c/x.txt", "x")
