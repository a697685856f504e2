-- link_sweep_json.lua -- sweep:write_json through a link under --out is refused
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "symbolic link"
-- absent: outside/s.json
-- absent: outside/s.csv
-- setup: ln -s ../outside out/link
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
local s = eha.sweep { design = "list", parameters = { { name = "a", values = { 1, 2 } } },
  evaluate = function(x) return { y = x.a } end }
try(s.write_json, s, "link/s.json")
try(s.write_csv, s, "link/s.csv")
