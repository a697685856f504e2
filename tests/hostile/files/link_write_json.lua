-- link_write_json.lua -- write_json through out/link -> ../outside is refused (the walk does not follow links)
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "'link' is a symbolic link"
-- absent: outside/a.json
-- setup: ln -s ../outside out/link
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_json, "link/a.json", { 1 })
