-- fake_timeout_env.lua -- a gnuplot that sleeps, EHALAB_GNUPLOT_TIMEOUT=1: killed after 1 s, nothing left
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "gnuplot did not finish within 1 s and was killed; nothing written to out/p.png"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\nexec sleep 100\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
-- env: EHALAB_GNUPLOT_TIMEOUT=1
-- time: 10
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
