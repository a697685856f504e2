-- ylabel_nul.lua -- a panel's ylabel with a NUL: refused
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result raised"
-- stdout: "NUL"
-- nostdout: "set terminal"
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.txt", panels = { { ylabel = "y\0z", series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
