-- link_final_csv.lua -- r:write_csv over a link to a file outside: the link is replaced, the target untouched
-- expect: exit 0
-- stdout: "result out/r.csv"
-- absent: outside/r.csv
-- setup: ln -s ../outside/r.csv out/r.csv
local eha = require "ehalab"
local act = require "act" ()
local r = assert(act:step { to = "1 mm", duration = "0.02 s" })
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(r.write_csv, r, "r.csv")
