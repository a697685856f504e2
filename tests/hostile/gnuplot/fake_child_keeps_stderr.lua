-- fake_child_keeps_stderr.lua -- gnuplot exits 0 with a whole PNG but leaves a child holding stderr: done at once
-- expect: exit 0
-- stdout: "result out/p.png"
-- present: gp
-- present: out/p.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\n%s\n' '(sleep 5 <&- >/dev/null &) ; printf "\\211PNG\\r\\n\\032\\n\\0\\0\\0\\0IEND\\256B\\140\\202"' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
-- time: 10
local eha = require "ehalab"
local function try(f, ...)
  local ok, a, b = pcall(f, ...)
  print("result", ok and tostring(a) or "raised", ok and tostring(b) or tostring(a))
end
try(eha.plot, { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
