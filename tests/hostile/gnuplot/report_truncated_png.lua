-- report_truncated_png.lua -- a report whose figure gnuplot truncates: the figure is not drawn, the Markdown is written
-- expect: exit 0
-- stdout: "result out/rep.md"
-- present: gp
-- present: out/rep.md
-- absent: out/rep-f.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\n%s\n' 'printf "\\211PNG\\r\\n\\032\\n"; printf "<svg>"' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local report = require "ehalab.report"
local rep = report.new { name = "rep", title = "t" }
rep:figure { id = "f", caption = "c", plot = { panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } } }
local md, failures = rep:write()
print("result", md, #failures, failures[1] and (failures[1].reason or failures[1].message or failures[1][2] or "?"))
