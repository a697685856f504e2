-- link_write_csv.lua -- r:write_csv through a link under --out is refused
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "symbolic link"
-- absent: outside/r.csv
-- setup: ln -s ../outside out/link
local eha = require "ehalab"
local act = require "act" ()
local r = assert(act:step { to = "1 mm", duration = "0.02 s" })
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(r.write_csv, r, "link/r.csv")
