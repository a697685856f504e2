-- nul_json.lua -- write_json("a\0b.json"): the NUL is refused, not cut to "a"
-- expect: exit 0
-- stdout: "result raised"
-- stdout: "NUL byte (at byte 2)"
-- absent: out/a
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_json, "a\0b.json", { 1 })
