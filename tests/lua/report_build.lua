-- ehalab.report and the bars of eha.plot: a report with three tables (one
-- with failed runs, one of numbers only, one of hostile text), a bar figure
-- and a line figure, written under --out out.  The procedures read the
-- numbers back with eha.read_csv and compare them with ==, and check the
-- messages for bad input.  Run by tests/report.t (from the script's folder,
-- with --out out), which compares the files themselves with the text they
-- must have.
local eha = require "ehalab"
local test = require "ehalab.test"
local report = require "ehalab.report"

local rep = report.new { name = "rep", title = "Report test: EHA | CVA" }
rep:paragraph("Step tests of two actuators; a run that failed is a cell with the reason.")
rep:table {
  id = "steps", caption = "Step responses",
  header = { "case", "x", "t_rise", "ok" }, units = { nil, "mm", "s" }, format = { nil, "%.2f", "%.3g" },
  rows = {
    { "10 mm", 10.004, 0.0123456, true },
    { "50 mm", 49.9951, 0.087, false },
    { "failed | run", 0 / 0, nil, nil },
    { "25 mm", "solver failed at t = 0.25 s", 7 },
  },
}
-- numbers that a short format would change: they must come back exactly
local values = {
  { 0.1, 1 / 3 },
  { 1e300, -2.5e-7 },
  { math.pi, 5e-324 },
  { -0.0, 1.2345678901234567e17 },
  { math.huge, -math.huge },
  { 2, 0 / 0 },
  { 0.1 + 0.2, 100 },
}
rep:heading("Numbers")
rep:table { id = "values", caption = "Exact values", header = { "a", "b" }, units = { "m", "" }, rows = values }
rep:table {
  id = "hostile", caption = "x](javascript:alert(1)) | y",
  header = { "text", "n" },
  rows = {
    { "a | b", 1 },
    { "line one\nline two", 2 },
    { 'say "hi", twice', 3 },
    { "[click](javascript:alert(1))", 4 },
    { "<script>alert(1)</script>", 5 },
    { "# not a heading", 6 },
    { "*bold* _it_ `code`", 7 },
  },
}
rep:heading("Figures")
rep:figure {
  id = "losses", caption = "Loss shares",
  plot = { title = "energy per component", panels = { {
    ylabel = "E [J]", categories = { "motor", "pump", "a'; system('touch pwned'); '" },
    series = { { label = "FPVS", y = { 41.5, 22, 9.25 }, style = "bars" },
               { label = "VPFS", y = { 12, 30.5, 4 }, style = "bars" } } } } },
}
rep:figure {
  id = "step", caption = "A line",
  plot = { xlabel = "t [s]", width = 640, height = 480,
           panels = { { ylabel = "x [mm]", series = { { label = "x", x = { 0, 0.1, 0.2, 0.3 }, y = { 0, 6, 9, 10 } } } } } },
}
local md, failures = rep:write()

-- the message of a call that must raise; called from a function of this
-- file (not a tail call), so that the message carries this file's line
local function err_of(fn, ...)
  local args = table.pack(...)
  local ok, e = pcall(function() local r = fn(table.unpack(args, 1, args.n)); return r end)
  return ok and "(no error)" or tostring(e)
end

test.procedure("report: files and return values", function(t)
  t:truth("REP-01", "rep:write() returns the Markdown path below --out", md == "out/rep.md", tostring(md))
  t:truth("REP-02", "no failures when gnuplot works", type(failures) == "table" and #failures == 0,
          failures and failures[1] and failures[1].reason)
  local again, f2 = rep:write()
  t:truth("REP-03", "writing again: the same path, nothing failed", again == md and #f2 == 0)
end)

test.procedure("report: the CSV gives the numbers back exactly", function(t)
  local csv = eha.read_csv("out/rep-values.csv")
  t:truth("REP-10", "header with the unit (a (m)) and without (b)", csv["a (m)"] ~= nil and csv.b ~= nil)
  t:truth("REP-11", "one row per row", #csv["a (m)"] == #values and #csv.b == #values)
  for i, row in ipairs(values) do
    for j, key in ipairs { "a (m)", "b" } do
      local want, got = row[j], csv[key][i]
      local same = want ~= want and got ~= got or got == want
      t:truth("REP-12", string.format("row %d, %s: %s read back as %s", i, key, eha.format_number(want),
              eha.format_number(got or 0 / 0)), same)
    end
  end
  local steps = eha.read_csv("out/rep-values.csv")
  t:truth("REP-13", "0.1 + 0.2 is not 0.3 after the round trip either", steps["a (m)"][7] == 0.1 + 0.2 and
          steps["a (m)"][7] ~= 0.3)
end)

test.procedure("report: eha.format_number", function(t)
  local cases = { { 0.1, "0.1" }, { 1 / 3, "0.3333333333333333" }, { 1e300, "1e300" }, { -2.5e-7, "-2.5e-7" },
                  { 3, "3" }, { 3.0, "3" }, { 0.1 + 0.2, "0.30000000000000004" }, { 5e-324, "5e-324" },
                  { math.huge, "inf" }, { -math.huge, "-inf" }, { 0 / 0, "nan" }, { math.maxinteger, "9223372036854775807" } }
  for _, c in ipairs(cases) do
    t:truth("REP-20", "format_number(" .. c[2] .. ")", eha.format_number(c[1]) == c[2], eha.format_number(c[1]))
  end
  t:truth("REP-21", "format_number of a string raises", err_of(eha.format_number, "x"):find("number expected", 1, true))
end)

test.procedure("report: bad input names the parameter", function(t)
  local function has(id, what, msg, frag)
    t:truth(id, what .. ": " .. frag, msg:find(frag, 1, true) ~= nil and msg:find("report_build.lua:", 1, true) ~= nil, msg)
  end
  local r2 = report.new { name = "bad" }
  has("REP-30", "name with a space", err_of(function() report.new { name = "a b" } end), "report.new: name 'a b'")
  has("REP-31", "unknown option", err_of(function() report.new { name = "a", titel = "x" } end),
      "report.new: unknown option 'titel'")
  has("REP-32", "id with a slash", err_of(function() r2:table { id = "a/b", header = { "x" }, rows = {} } end),
      "report:table: id 'a/b'")
  r2:table { id = "t", header = { "x" }, rows = {} }
  has("REP-33", "id twice", err_of(function() r2:table { id = "t", header = { "x" }, rows = {} } end),
      "report:table: id 't' is given twice")
  has("REP-34", "a row longer than the header",
      err_of(function() r2:table { id = "u", header = { "x" }, rows = { { 1, 2 } } } end),
      "report:table 'u': rows[1] has 2 cells, the header 1 columns")
  has("REP-35", "a cell that is a table",
      err_of(function() r2:table { id = "v", header = { "x" }, rows = { { {} } } } end),
      "report:table 'v': rows[1][1] is a table (a cell is a number, a string, a boolean or nil)")
  has("REP-36", "a format that is no number format",
      err_of(function() r2:table { id = "w", header = { "x" }, rows = {}, format = { "%q%q" } } end),
      "report:table 'w': format[1] = '%q%q' is not a number format")
  has("REP-37", "%d for a fraction",
      err_of(function() r2:table { id = "y", header = { "x" }, rows = { { 1.5 } }, format = { "%d" } } end),
      "report:table 'y': rows[1][1] = 1.5 cannot be written with format '%d'")
  has("REP-38", "a figure with its own output",
      err_of(function() r2:figure { id = "f", plot = { output = "x.png", panels = {} } } end),
      "report:figure 'f': leave plot.output out")
  has("REP-39", "units longer than the header",
      err_of(function() r2:table { id = "z", header = { "x" }, units = { "m", "s" }, rows = {} } end),
      "report:table 'z': units has 2 entries for 1 columns")
end)

test.procedure("eha.plot: bars, categories and their errors", function(t)
  local function plot_err(panel, extra)
    local d = { panels = { panel } }
    for k, v in pairs(extra or {}) do d[k] = v end
    return err_of(eha.plot, d)
  end
  local function has(id, what, msg, frag)
    t:truth(id, what .. ": " .. frag, msg:find(frag, 1, true) ~= nil and msg:find("report_build.lua:", 1, true) ~= nil, msg)
  end
  local cats = { "motor", "pump", "valves" }
  has("PLT-01", "a category count that differs from y",
      plot_err { categories = cats, series = { { y = { 1, 2 }, style = "bars" } } },
      "plot: panel 1, series 1: y has 2 values, the panel has 3 categories (x left out: one y per category)")
  has("PLT-02", "an unknown style",
      plot_err { categories = cats, series = { { y = { 1, 2, 3 }, style = "bar" } } },
      "plot: panel 1, series 1: style 'bar' (accepted: lines, points, bars)")
  has("PLT-03", "bars on a log axis",
      plot_err({ categories = cats, series = { { y = { 1, 2, 3 }, style = "bars" } } }, { logx = true }),
      "plot: panel 1, series 1: style 'bars' on a logarithmic x axis (logx = true): bars need a linear axis")
  has("PLT-04", "stacked without bars",
      plot_err { stacked = true, series = { { x = { 1, 2 }, y = { 1, 2 } } } },
      "plot: panel 1: stacked = true, but no series has style = \"bars\"")
  has("PLT-05", "x left out without categories",
      plot_err { series = { { y = { 1, 2 }, style = "bars" } } },
      "plot: panel 1, series 1: 'x' must be a list of numbers (it may be left out only when the panel has 'categories' or 'xtics')")
  has("PLT-06", "a category that is not a string",
      plot_err { categories = { "a", 2024 }, series = { { y = { 1, 2 }, style = "bars" } } },
      "plot: panel 1: categories[2] is a number: a category is a name (a string, e.g. \"2024\")")
  has("PLT-07", "categories and xtics both",
      plot_err { categories = cats, xtics = cats, series = { { y = { 1, 2, 3 } } } },
      "plot: panel 1: give 'categories' or 'xtics', not both")
  has("PLT-08", "points = true with style bars",
      plot_err { categories = cats, series = { { y = { 1, 2, 3 }, style = "bars", points = true } } },
      "plot: panel 1, series 1: points = true and style = 'bars' disagree")
  has("PLT-09", "a misspelt series option",
      plot_err { categories = cats, series = { { y = { 1, 2, 3 }, stlye = "bars" } } },
      "plot: panel 1, series 1: unknown option 'stlye' (did you mean 'style'?)")
  has("PLT-10", "a misspelt panel option",
      plot_err { categorys = cats, series = { { x = { 1 }, y = { 1 } } } },
      "plot: panel 1: unknown option 'categorys' (did you mean 'categories'?)")
  has("PLT-11", "xtics pairs must be { position, name }",
      plot_err { xtics = { { 1, "a" }, { "b", 2 } }, series = { { y = { 1, 2 }, style = "bars" } } },
      "plot: panel 1: xtics[2] must be { position (a number), name (a string) }")
  -- a figure with named tics at chosen positions, x left out: the positions
  local ok, why = eha.plot { output = "xtics.svg", panels = { {
    xtics = { { 0.5, "idle" }, { 2, "cruise" }, { 3.5, "landing" } },
    series = { { label = "P", y = { 1, 5, 3 }, style = "bars" }, { label = "bound", y = { 4, 4, 4 } } } } } }
  t:truth("PLT-20", "xtics { position, name } with x left out draws", ok == "out/xtics.svg", tostring(why))
  -- three panels: named tics, stacked categories, plain numbers (the settings of one do not leak)
  ok, why = eha.plot { output = "multi.png", title = "three panels", panels = {
    { xtics = { "a", "b" }, series = { { y = { 1, 2 }, style = "bars" } } },
    { categories = { "motor", "pump", "valve" }, stacked = true,
      series = { { label = "copper", y = { 3, 0, 1 }, style = "bars" }, { label = "iron", y = { 1, 2, -0.5 }, style = "bars" } } },
    { ylabel = "x", series = { { x = { 0, 10 }, y = { 0, 1 }, points = true } } } } }
  t:truth("PLT-21", "three panels with named tics, stacked categories and numbers draw", ok == "out/multi.png", tostring(why))
end)
