-- link_to_self.lua -- out/self -> . (inside --out): still refused, links are never followed
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "'self' is a symbolic link"
-- absent: out/x.txt
-- setup: ln -s . out/self
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "self/x.txt", "x")
