-- final_is_folder.lua -- the name is an existing folder: nil and the name, no temporary left
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "cannot write 'out/d'"
-- setup: mkdir out/d
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "d", "x")
