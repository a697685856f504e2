-- fake_timeout_negative.lua -- EHALAB_GNUPLOT_TIMEOUT=-5: refused (a number > 0)
-- expect: exit 0
-- stdout: "a number > 0"
-- present: gp
-- setup: printf '#!/bin/sh\ncat > /dev/null\n%s\n' 'exit 0' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
-- env: EHALAB_GNUPLOT_TIMEOUT=-5
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
