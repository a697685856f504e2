-- ehalab.report when gnuplot fails (tests/report.t runs this with
-- EHALAB_GNUPLOT=/bin/false and --out out): the Markdown and the CSV are
-- still written, the figure is listed as not drawn with gnuplot's reason,
-- and rep:write() returns the failures.  And a report whose files would
-- leave --out is refused before anything is written there.
local eha = require "ehalab"
local test = require "ehalab.test"
local report = require "ehalab.report"

local rep = report.new { name = "nognuplot", title = "Without gnuplot" }
rep:table { id = "t", header = { "x", "y" }, rows = { { 1, 2.5 }, { 2, 0.1 } } }
rep:figure { id = "bars", caption = "Bars",
             plot = { panels = { { categories = { "a", "b" }, series = { { y = { 1, 2 }, style = "bars" } } } } } }
local md, failures = rep:write()

local function err_of(fn, ...)
  local args = table.pack(...)
  local ok, e = pcall(function() local r = fn(table.unpack(args, 1, args.n)); return r end)
  return ok and "(no error)" or tostring(e)
end

test.procedure("report: gnuplot fails", function(t)
  t:truth("FAIL-01", "the Markdown is written all the same", md == "out/nognuplot.md", tostring(md))
  t:truth("FAIL-02", "two failures: the PNG and the SVG", type(failures) == "table" and #failures == 2)
  local f1, f2 = failures[1] or {}, failures[2] or {}
  t:truth("FAIL-03", "the PNG, of Figure 1, with gnuplot's reason", f1.file == "nognuplot-bars.png" and
          f1.what == "Figure 1" and f1.reason == "gnuplot failed (exit status 1)", tostring(f1.reason))
  t:truth("FAIL-04", "the SVG likewise", f2.file == "nognuplot-bars.svg" and f2.reason == f1.reason)
  local csv = eha.read_csv("out/nognuplot-t.csv")
  t:truth("FAIL-05", "the CSV is written", csv.x[2] == 2 and csv.y[2] == 0.1)
end)

test.procedure("report: nothing outside --out", function(t)
  local msg = err_of(report.new, { name = "../escape" })
  t:truth("FAIL-10", "a name with '..' is refused at once",
          msg:find("report.new: name '../escape' leaves the output folder", 1, true), msg)
  msg = err_of(report.new, { name = "sub/../../escape" })
  t:truth("FAIL-11", "... also inside the name", msg:find("name 'sub/../../escape' leaves the output folder", 1, true), msg)
  msg = err_of(report.new, { name = "/tmp/abs" })
  t:truth("FAIL-12", "an absolute name is refused", msg:find("report.new: name '/tmp/abs' leaves the output folder", 1, true), msg)
  -- and eha.plot, which draws the figures, keeps to --out by itself
  msg = err_of(eha.plot, { output = "../escape.png", panels = { { series = { { x = { 1 }, y = { 1 } } } } } })
  t:truth("FAIL-13", "eha.plot outside --out raises", msg:find("output path '../escape.png' leaves the output folder", 1, true), msg)
  local sub = report.new { name = "sub/inner" }
  sub:table { id = "t", header = { "x" }, rows = { { 1 } } }
  local p = sub:write()
  t:truth("FAIL-14", "a folder below --out is fine", p == "out/sub/inner.md", tostring(p))
end)
