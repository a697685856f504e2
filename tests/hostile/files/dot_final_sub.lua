-- dot_final_sub.lua -- "sub/." names a folder, not a file
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "names a folder"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "sub/.", "x")
