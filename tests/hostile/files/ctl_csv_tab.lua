-- ctl_csv_tab.lua -- r:write_csv with a tab in the name: refused
-- expect: exit 0
-- stdout: "result raised"
-- stdout: "control character (0x09"
local eha = require "ehalab"
local act = require "act" ()
local r = assert(act:step { to = "1 mm", duration = "0.02 s" })
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(r.write_csv, r, "a\tb.csv")
