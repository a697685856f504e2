-- out_is_link.lua -- --out itself is a link the user made: followed (the user named it)
-- expect: exit 0
-- stdout: "result out/x.txt"
-- present: real_out
-- present: real_out/x.txt
-- setup: rmdir out && mkdir real_out && ln -s real_out out
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "x.txt", "x")
