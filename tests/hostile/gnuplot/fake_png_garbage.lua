-- fake_png_garbage.lua -- gnuplot exits 0 after bytes that are no PNG: nil
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "wrote no PNG"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\n%s\n' 'echo hello' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
