-- fake_timeout_bad_env.lua -- EHALAB_GNUPLOT_TIMEOUT=abc: the variable is named, nothing started
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "EHALAB_GNUPLOT_TIMEOUT='abc'"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\n%s\n' 'exit 0' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
-- env: EHALAB_GNUPLOT_TIMEOUT=abc
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
