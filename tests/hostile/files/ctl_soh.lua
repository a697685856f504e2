-- ctl_soh.lua -- a name with \1: refused as a control character
-- expect: exit 0
-- stdout: "result raised"
-- stdout: "control character (0x01 at byte 1)"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "\1.txt", "x")
