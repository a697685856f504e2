-- link_final_json.lua -- write_json over a link to a file outside: the link is replaced
-- expect: exit 0
-- stdout: "result out/j.json"
-- absent: outside/j.json
-- setup: ln -s ../outside/j.json out/j.json
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_json, "j.json", { a = 1 })
