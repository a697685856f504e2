-- fake_svg_whole.lua -- an SVG that ends with </svg> (and blank lines) is written
-- expect: exit 0
-- stdout: "result out/p.svg"
-- present: gp
-- present: out/p.svg
-- setup: printf '#!/bin/sh\ncat > /dev/null\n%s\n' 'printf "<svg>\\n</svg>\\n\\n"' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.svg", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
