-- nul_first.lua -- a name that starts with a NUL: refused
-- expect: exit 0
-- stdout: "NUL byte (at byte 1)"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "\0x.txt", "x")
