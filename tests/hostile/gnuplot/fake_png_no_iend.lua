-- fake_png_no_iend.lua -- gnuplot exits 0 after a PNG without its IEND chunk (a full disk): nil, nothing renamed
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "the PNG gnuplot wrote is incomplete"
-- stdout: "no IEND"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\n%s\n' 'printf "\\211PNG\\r\\n\\032\\n\\0\\0\\0\\rIHDR"' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
