-- nul_in_folder.lua -- a NUL inside a folder component: refused
-- expect: exit 0
-- stdout: "NUL byte (at byte 2)"
-- absent: out/d
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "d\0/x.txt", "x")
