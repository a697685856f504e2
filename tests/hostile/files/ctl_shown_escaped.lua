-- ctl_shown_escaped.lua -- the refused name is shown with its control characters escaped
-- expect: exit 0
-- stdout: "'a\\nb\\x0dc.txt'"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "a\nb\rc.txt", "x")
