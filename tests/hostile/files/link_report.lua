-- link_report.lua -- a report named below a link under --out: nothing lands outside
-- expect: exit 0 2
-- stdout: "symbolic link"
-- absent: outside/rep.md
-- setup: ln -s ../outside out/link
local eha = require "ehalab"
local report = require "ehalab.report"
local rep = report.new { name = "link/rep", title = "t" }
rep:paragraph("text")
print("result", pcall(rep.write, rep))
