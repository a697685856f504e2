-- ctl_json_newline.lua -- write_json with a newline in the name: refused
-- expect: exit 0
-- stdout: "result raised"
-- stdout: "control character"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_json, "a\nb.json", { 1 })
