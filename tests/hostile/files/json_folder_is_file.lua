-- json_folder_is_file.lua -- write_json through a file as a folder: a clear message
-- expect: exit 0
-- stdout: "'f' is not a folder"
-- setup: printf x > out/f
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_json, "f/x.json", { 1 })
