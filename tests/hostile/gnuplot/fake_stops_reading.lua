-- fake_stops_reading.lua -- gnuplot that exits 0 without reading a 4 MB stream: nil, 'stopped reading'
-- expect: exit 0
-- stdout: "result nil"
-- stdout: "stopped reading"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\nexit 0\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
local x, y = {}, {}
for i = 1, 200000 do x[i] = i; y[i] = i end
try(eha.plot, { output = "p.png", panels = { { series = { { x = x, y = y } } } } })
