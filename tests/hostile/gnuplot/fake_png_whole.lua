-- fake_png_whole.lua -- a whole PNG (signature ... IEND) from a fake gnuplot is written
-- expect: exit 0
-- stdout: "result out/p.png"
-- present: gp
-- present: out/p.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\n%s\n' 'printf "\\211PNG\\r\\n\\032\\n\\0\\0\\0\\0IEND\\256B\\140\\202"' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
