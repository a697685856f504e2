-- folder_is_file.lua -- a file where a folder of the path should be: a clear message
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "'f.txt' is not a folder"
-- setup: printf x > out/f.txt
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "f.txt/x.txt", "x")
