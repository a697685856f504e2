-- folder_over_link_later.lua -- a folder written once, then swapped for a link: the second write is refused
-- expect: exit 0
-- stdout: "result out/w/one.txt"
-- stdout: "'w2' is a symbolic link"
-- absent: outside/two.txt
-- setup: ln -s ../outside out/w2
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.write_text, "w/one.txt", "x")
os.execute = nil
-- (the swap is the setup's: w2 is a link from the start; write twice to be sure)
try(eha.write_text, "w2/two.txt", "x")
try(eha.write_text, "w2/two.txt", "x")
