-- ctl_in_folder.lua -- a newline in a folder component: refused, no folder made
-- expect: exit 0
-- stdout: "control character (0x0a at byte 2)"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "d\n/x.txt", "x")
