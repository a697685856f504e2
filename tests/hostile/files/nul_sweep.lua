-- nul_sweep.lua -- sweep:write_json with a NUL in the name: refused
-- expect: exit 0
-- stdout: "result raised"
-- stdout: "NUL byte"
-- absent: out/s.json
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
local s = eha.sweep { design = "list", parameters = { { name = "a", values = { 1 } } },
  evaluate = function(x) return { y = x.a } end }
try(s.write_json, s, "s.json\0/../../x")
