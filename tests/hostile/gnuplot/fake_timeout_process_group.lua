-- fake_timeout_process_group.lua -- a gnuplot whose child keeps running: the whole group is killed at the timeout
-- expect: exit 0
-- stdout: "did not finish within 1 s"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\nsleep 100 &\nsleep 100\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
-- env: EHALAB_GNUPLOT_TIMEOUT=1
-- time: 10
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
