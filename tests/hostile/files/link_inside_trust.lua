-- link_inside_trust.lua -- --trust follows a link under --out (documented)
-- expect: exit 0
-- args: --trust
-- stdout: "result out/alias/x.txt"
-- present: out/real/x.txt
-- setup: mkdir out/real && ln -s real out/alias
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "alias/x.txt", "x")
