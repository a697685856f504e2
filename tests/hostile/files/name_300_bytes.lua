-- name_300_bytes.lua -- a 300-byte file name: nil and how long a name may be
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "longer than 255 bytes"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, ("n"):rep(300), "x")
