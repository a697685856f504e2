-- fake_time_limit.lua -- a hanging gnuplot and --time-limit 2: killed at the script's deadline
-- expect: exit 0 2
-- args: --time-limit 2
-- nostdout: "result out"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\nexec sleep 100\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
-- time: 12
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
