-- ctl_vt.lua -- a name with a vertical tab: refused
-- expect: exit 0
-- stdout: "control character (0x0b"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "a\vb.txt", "x")
