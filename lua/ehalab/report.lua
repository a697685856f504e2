-- ehalab.report: the report of a study, under --out.
--
--   local report = require "ehalab.report"
--   local rep = report.new { name = "yang2024", title = "Yang 2024: load spectrum" }
--   rep:paragraph("Energy per component over the spectrum.")
--   rep:table { id = "losses", caption = "Losses", header = { "component", "E" }, units = { nil, "J" },
--               rows = { { "motor", 12.5 }, { "pump", 0 / 0 } }, format = { nil, "%.1f" } }
--   rep:figure { id = "shares", caption = "Loss shares", plot = { panels = { ... } } }
--   local md, failures = rep:write()
--
-- Files: <name>.md, <name>-<table id>.csv, <name>-<figure id>.png and .svg,
-- each written through eha.write_text or eha.plot: below --out, to a
-- temporary name and renamed, so an interrupted run leaves no half file.
-- A figure gnuplot could not draw does not lose the report: the Markdown
-- and the CSVs are written, the figure is shown as not drawn with the
-- reason, and rep:write() returns it among the failures.  See ehalab-lua(7),
-- REPORTS.
local core = require "ehalab.core"

local M = {}

local Report = {}
Report.__index = Report

-- ----------------------------------------------------------- text helpers

-- Markdown: every character that can start markup is escaped with a
-- backslash (CommonMark allows it before any ASCII punctuation), so that text
-- from a run (a failure's message, a component's name) can never become a
-- link, an image, HTML or a table column.
local function md_inline(s)
  return (tostring(s):gsub("[\\`*_%[%]<>|&~#]", "\\%0"))
end

-- a table cell: one line, newlines as <br> (GitHub's way), "-" when empty
local function md_cell(s)
  s = md_inline(s):gsub("\r\n", "<br>"):gsub("[\r\n]", "<br>")
  return s == "" and "-" or s
end

-- one line of a caption or heading: newlines become spaces
local function md_line(s)
  return (md_inline(s):gsub("[\r\n]+", " "))
end

-- a paragraph: lines kept (a blank line starts a new paragraph), each
-- line's start made plain text (no list, heading, quote or code block)
local function md_paragraph(s)
  local out = {}
  for line in (tostring(s) .. "\n"):gmatch("([^\n]*)\n") do
    line = md_inline(line:gsub("\r$", ""):gsub("^%s+", ""))
    line = line:gsub("^([-+=])", "\\%1"):gsub("^(%d+)([.)])", "%1\\%2")
    out[#out + 1] = line
  end
  return table.concat(out, "\n")
end

-- CSV (RFC 4180): a field with a comma, a quote, a line break or outer
-- spaces is quoted and its quotes doubled; one starting with '#' too, since
-- eha.read_csv skips lines starting with '#'
local function csv_field(s)
  if s:find('[,"\r\n]') or s:find("^[%s#]") or s:find("%s$") then
    return '"' .. s:gsub('"', '""') .. '"'
  end
  return s
end

local function is_nan(v) return type(v) == "number" and v ~= v end

-- the file name part of a path: links in the Markdown are relative to it
local function basename(p) return (p:match("[^/]*$")) end

local function fail(level, fmt, ...)
  error(string.format(fmt, ...), level + 1)
end

local function check_keys(t, what, known)
  for k in pairs(t) do
    local found = false
    for _, name in ipairs(known) do found = found or k == name end
    if not found then
      fail(3, "%s: unknown option '%s' (known: %s)", what, tostring(k), table.concat(known, ", "))
    end
  end
end

-- ids and names become file names: no spaces, quotes or markup in them
local ID = "^[%w_][%w_%.%-]*$"

-- ------------------------------------------------------------- the report

-- report.new{ name = "yang2024", title = "..." } -> a report
function M.new(opts)
  if type(opts) ~= "table" then
    fail(2, "report.new: expects a table { name = ..., title = ... }, got a %s", type(opts))
  end
  check_keys(opts, "report.new", { "name", "title" })
  local name = opts.name
  if type(name) ~= "string" or not (name:match("^[%w_%.%-/]+$") and basename(name):match(ID)) then
    fail(2, "report.new: name %s: letters, digits, '_', '-' and '.' (and '/' for a folder below --out); "
         .. "it names the files <name>.md, <name>-<id>.csv, ...", type(name) == "string" and ("'" .. name .. "'")
         or ("is a " .. type(name)))
  end
  -- the report lives below --out, also under --trust: a name that would
  -- leave it is refused here, before a study spends its time
  if name:find("^/") or ("/" .. name .. "/"):find("/%.%./") then
    fail(2, "report.new: name '%s' leaves the output folder: the report's files go below --out "
         .. "(a relative name without '..')", name)
  end
  if opts.title ~= nil and type(opts.title) ~= "string" then
    fail(2, "report.new: title is a %s (a string, or leave it out for the name)", type(opts.title))
  end
  return setmetatable({ name = name, title = opts.title or name, parts = {}, tables = {}, figures = {},
                        ids = { table = {}, figure = {} } }, Report)
end

-- rep:heading(text [, level]): a heading, level 1 to 6 (default 2; the title is 1)
function Report:heading(text, level)
  level = level or 2
  if math.type(level) ~= "integer" or level < 1 or level > 6 then
    fail(2, "report:heading: level %s (1 to 6)", tostring(level))
  end
  if type(text) ~= "string" and type(text) ~= "number" then
    fail(2, "report:heading: the text is a %s (a string)", type(text))
  end
  self.parts[#self.parts + 1] = string.rep("#", level) .. " " .. md_line(text)
  return self
end

-- rep:paragraph(text): plain text, escaped (nothing in it becomes markup)
function Report:paragraph(text)
  if type(text) ~= "string" and type(text) ~= "number" then
    fail(2, "report:paragraph: the text is a %s (a string)", type(text))
  end
  self.parts[#self.parts + 1] = md_paragraph(text)
  return self
end

-- rep:markdown(text): Markdown the script wrote itself, as it is
function Report:markdown(text)
  if type(text) ~= "string" then fail(2, "report:markdown: the text is a %s (a string)", type(text)) end
  self.parts[#self.parts + 1] = text
  return self
end

local function check_id(self, kind, id)
  if type(id) ~= "string" or not id:match(ID) then
    fail(3, "report:%s: id %s: letters, digits, '_', '-' and '.' (it names the file %s-<id>.%s)", kind,
         type(id) == "string" and ("'" .. id .. "'") or ("is a " .. type(id)), self.name,
         kind == "table" and "csv" or "png")
  end
  if self.ids[kind][id] then fail(3, "report:%s: id '%s' is given twice", kind, id) end
  self.ids[kind][id] = true
end

-- the highest integer key of t, and whether every key is an integer >= 1
local function extent(t)
  local n, ok = 0, true
  for k in pairs(t) do
    if math.type(k) == "integer" and k >= 1 then
      if k > n then n = k end
    else
      ok = false
    end
  end
  return n, ok
end

--[[
rep:table{ id =, caption =, header = { names }, units = { per column },
           rows = { { cells }, ... }, format = { per column } or one format }
Cells are numbers, strings, booleans or nil.  In the Markdown a number is
written with its column's format (default: an integer as it is, a float
with 6 significant digits), NaN and empty cells as "-"; in the CSV every
number has the fewest digits that read back as the same double
(eha.format_number), NaN is "nan" and an empty cell empty.  The table is
taken as it is now: changing the rows afterwards changes nothing.
]]
function Report:table(t)
  if type(t) ~= "table" then fail(2, "report:table: expects a table { id =, header =, rows = }, got a %s", type(t)) end
  check_keys(t, "report:table", { "id", "caption", "header", "units", "rows", "format" })
  check_id(self, "table", t.id)
  local what = "report:table '" .. t.id .. "'"
  if t.caption ~= nil and type(t.caption) ~= "string" then fail(2, "%s: caption is a %s (a string)", what, type(t.caption)) end
  local header = t.header
  if type(header) ~= "table" or #header == 0 then fail(2, "%s: header must be a list of column names", what) end
  local ncol, ok = extent(header)
  if not ok or ncol ~= #header then fail(2, "%s: header must be a list { \"name\", ... } (keys 1..n)", what) end
  for i = 1, ncol do
    if type(header[i]) ~= "string" then fail(2, "%s: header[%d] is a %s (a column name is a string)", what, i, type(header[i])) end
  end
  local units = t.units or {}
  if type(units) ~= "table" then fail(2, "%s: units must be a list, one unit per column (nil or \"\" for none)", what) end
  local nu, uok = extent(units)
  if not uok or nu > ncol then fail(2, "%s: units has %s entries for %d columns", what, uok and nu or "non-integer", ncol) end
  for i = 1, ncol do
    if units[i] ~= nil and type(units[i]) ~= "string" then fail(2, "%s: units[%d] is a %s (a string)", what, i, type(units[i])) end
  end
  local format = t.format or {}
  if type(format) == "string" then
    local one = format
    format = {}
    for i = 1, ncol do format[i] = one end
  end
  if type(format) ~= "table" then fail(2, "%s: format must be a string or a list, one format per column", what) end
  local nf, fok = extent(format)
  if not fok or nf > ncol then fail(2, "%s: format has %s entries for %d columns", what, fok and nf or "non-integer", ncol) end
  for i = 1, ncol do
    local f = format[i]
    if f ~= nil and (type(f) ~= "string" or not pcall(string.format, f, 1.0)) then
      fail(2, "%s: format[%d] = %s is not a number format (such as \"%%.1f\" or \"%%.3g\")", what, i,
           type(f) == "string" and ("'" .. f .. "'") or ("a " .. type(f)))
    end
  end
  local rows = t.rows
  if type(rows) ~= "table" then fail(2, "%s: rows must be a list of rows { { cell, ... }, ... }", what) end
  local nrow, rok = extent(rows)
  if not rok then fail(2, "%s: rows must be a list (keys 1..n)", what) end

  -- the header lines
  local names, csvh, numeric = {}, {}, {}
  for i = 1, ncol do
    local u = units[i]
    local full = (u and u ~= "") and (header[i] .. " (" .. u .. ")") or header[i]
    names[i] = md_cell(full)
    csvh[i] = csv_field(full)
  end
  local md_rows, csv_rows = {}, { table.concat(csvh, ",") }
  for r = 1, nrow do
    local row = rows[r]
    if type(row) ~= "table" then fail(2, "%s: rows[%d] is a %s (a row is a list of cells)", what, r, type(row)) end
    local n, cok = extent(row)
    if not cok then fail(2, "%s: rows[%d] has a key that is not a column number", what, r) end
    if n > ncol then fail(2, "%s: rows[%d] has %d cells, the header %d columns", what, r, n, ncol) end
    local md, csv = {}, {}
    for c = 1, ncol do
      local v = row[c]
      local tv = type(v)
      if tv == "number" then
        numeric[c] = true
        if v ~= v then
          md[c] = "-"
        elseif format[c] then
          local fok2, s = pcall(string.format, format[c], v)
          if not fok2 then
            fail(2, "%s: rows[%d][%d] = %s cannot be written with format '%s' (%s)", what, r, c,
                 core.format_number(v), format[c], s)
          end
          md[c] = md_cell(s)
        elseif math.type(v) == "integer" then
          md[c] = tostring(v)
        else
          md[c] = md_cell(string.format("%.6g", v))
        end
        csv[c] = core.format_number(v)
      elseif tv == "string" then
        md[c] = md_cell(v)
        csv[c] = csv_field(v)
      elseif tv == "boolean" then
        md[c] = tostring(v)
        csv[c] = tostring(v)
      elseif tv == "nil" then
        md[c] = "-"
        csv[c] = ""
      else
        fail(2, "%s: rows[%d][%d] is a %s (a cell is a number, a string, a boolean or nil)", what, r, c, tv)
      end
    end
    md_rows[r] = "| " .. table.concat(md, " | ") .. " |"
    csv_rows[#csv_rows + 1] = table.concat(csv, ",")
  end
  local rule = {}
  for c = 1, ncol do rule[c] = numeric[c] and "---:" or "---" end
  local lines = { "| " .. table.concat(names, " | ") .. " |", "| " .. table.concat(rule, " | ") .. " |" }
  for _, l in ipairs(md_rows) do lines[#lines + 1] = l end
  local entry = { kind = "table", id = t.id, number = #self.tables + 1, caption = t.caption,
                  file = self.name .. "-" .. t.id .. ".csv", markdown = table.concat(lines, "\n"),
                  csv = table.concat(csv_rows, "\n") .. "\n" }
  self.tables[#self.tables + 1] = entry
  self.parts[#self.parts + 1] = entry
  return self
end

-- rep:figure{ id =, caption =, plot = <an eha.plot description without output> }
function Report:figure(t)
  if type(t) ~= "table" then fail(2, "report:figure: expects a table { id =, caption =, plot = }, got a %s", type(t)) end
  check_keys(t, "report:figure", { "id", "caption", "plot" })
  check_id(self, "figure", t.id)
  local what = "report:figure '" .. t.id .. "'"
  if t.caption ~= nil and type(t.caption) ~= "string" then fail(2, "%s: caption is a %s (a string)", what, type(t.caption)) end
  if type(t.plot) ~= "table" then
    fail(2, "%s: plot must be an eha.plot description { panels = { ... } }, got a %s", what, type(t.plot))
  end
  if t.plot.output ~= nil then
    fail(2, "%s: leave plot.output out: the report names the files %s-%s.png and .svg", what, self.name, t.id)
  end
  local plot = {}
  for k, v in pairs(t.plot) do plot[k] = v end
  local entry = { kind = "figure", id = t.id, number = #self.figures + 1, caption = t.caption, plot = plot,
                  png = { file = self.name .. "-" .. t.id .. ".png" }, svg = { file = self.name .. "-" .. t.id .. ".svg" } }
  self.figures[#self.figures + 1] = entry
  self.parts[#self.parts + 1] = entry
  return self
end

-- ------------------------------------------------------------ the Markdown

local function link(file)
  local b = basename(file)
  return "[" .. md_inline(b) .. "](" .. b .. ")"
end

local function table_md(e)
  local head = "**Table " .. e.number .. ".**" .. (e.caption and (" " .. md_line(e.caption)) or "")
  if e.path then
    head = head .. " (" .. link(e.file) .. ")"
  else
    head = head .. " (CSV not written: " .. md_line(e.error or "not written yet") .. ")"
  end
  return head .. "\n\n" .. e.markdown
end

local function figure_md(e)
  local label = "Figure " .. e.number .. "."
  local cap = e.caption and (" " .. md_line(e.caption)) or ""
  local out = {}
  if e.png.path then
    out[#out + 1] = "![" .. md_line(label .. (e.caption and (" " .. e.caption) or "")) .. "](" .. basename(e.png.file) .. ")\n"
  end
  local notes = {}
  if e.svg.path then notes[#notes + 1] = link(e.svg.file) end
  if not e.png.path and not e.svg.path and e.png.error == e.svg.error then
    notes[#notes + 1] = "not drawn: " .. md_line(e.png.error or "not drawn yet")
  else
    if not e.png.path then notes[#notes + 1] = "PNG not drawn: " .. md_line(e.png.error or "not drawn yet") end
    if not e.svg.path then notes[#notes + 1] = "SVG not drawn: " .. md_line(e.svg.error or "not drawn yet") end
  end
  out[#out + 1] = "**" .. label .. "**" .. cap .. " (" .. table.concat(notes, "; ") .. ")"
  return table.concat(out, "\n")
end

function Report:_markdown()
  local out = { "# " .. md_line(self.title) }
  for _, p in ipairs(self.parts) do
    if type(p) == "string" then out[#out + 1] = p
    elseif p.kind == "table" then out[#out + 1] = table_md(p)
    else out[#out + 1] = figure_md(p) end
  end
  local files = {}
  local function item(f, what)
    if f.path then
      files[#files + 1] = "- " .. link(f.file) .. ": " .. what
    else
      files[#files + 1] = "- " .. md_inline(basename(f.file)) .. ": " .. what .. ", not written: " ..
                          md_line(f.error or "not written yet")
    end
  end
  for _, e in ipairs(self.tables) do item(e, "Table " .. e.number) end
  for _, e in ipairs(self.figures) do
    item(e.png, "Figure " .. e.number)
    item(e.svg, "Figure " .. e.number)
  end
  if #files > 0 then
    out[#out + 1] = "## Files"
    out[#out + 1] = table.concat(files, "\n")
  end
  return table.concat(out, "\n\n") .. "\n"
end

--[[
rep:write() -> markdown_path, failures
Draws every figure and writes every CSV not written yet (figures first: a
description eha.plot refuses raises before any file is written), then the
Markdown, which ends with the list of the files.  failures is a list (empty
when all went well) of { file = <name below --out>, what = "Figure 2",
reason = <message> } for each file not written, such as a PNG when gnuplot
is missing.  When the Markdown itself cannot be written: nil, message,
failures.  A path that leaves --out raises (the sandbox's rule).  Calling
it again writes what was added since, retries what failed, and rewrites the
Markdown.
]]
function Report:write()
  local failures = {}
  for _, e in ipairs(self.figures) do
    for _, f in ipairs { e.png, e.svg } do
      if not f.path then
        local plot = {}
        for k, v in pairs(e.plot) do plot[k] = v end
        plot.output = f.file
        local path, why = core.plot(plot)
        f.path, f.error = path, path == nil and tostring(why) or nil
        if not path then failures[#failures + 1] = { file = f.file, what = "Figure " .. e.number, reason = f.error } end
      end
    end
  end
  for _, e in ipairs(self.tables) do
    if not e.path then
      local path, why = core.write_text(e.file, e.csv)
      e.path, e.error = path, path == nil and tostring(why) or nil
      if not path then failures[#failures + 1] = { file = e.file, what = "Table " .. e.number, reason = e.error } end
    end
  end
  local path, why = core.write_text(self.name .. ".md", self:_markdown())
  if not path then return nil, why, failures end
  return path, failures
end

M.Report = Report
-- --------------------------------------------- the studies' tables and figures

--[[
The standard report of each study of ehalab-lua(7) STUDIES, for any
actuator: a table (and its CSV) and the figures a reader compares.  Each
takes the study's result as it is returned (one condition or the list) and
{ id = <prefix of the table and figure ids>, title = <caption prefix> }.
A condition that failed is a row with its reason.
]]

local FIGURE_POINTS = 600       -- points of a time series in a figure: enough to draw, not to read

local function as_list(x) return x.n and x or { x, n = 1 } end
local function prefix(opts, default)
  opts = opts or {}
  return opts.id or default, opts.title and (opts.title .. ": ") or ""
end

-- report.series(r, names, scale): every k-th sample of a result's channels, at most FIGURE_POINTS
-- (600: enough to draw), each times its scale (1 when absent), as lists for eha.plot
local function series_of(r, names, scale)
  local step = math.max(1, r.n // FIGURE_POINTS)
  local out = {}
  for i, name in ipairs(names) do
    local all, keep = r:series(name), {}
    for k = 1, r.n, step do keep[#keep + 1] = all[k] * (scale and scale[i] or 1) end
    out[i] = keep
  end
  return out
end

M.series = series_of

local STAGES = { "drive", "motor", "pump", "lines", "cylinder", "other" }

-- rep:load_spectra(ls, opts): act:load_spectrum's conditions
function Report:load_spectra(ls, opts)
  local id, title = prefix(opts, "load-spectra")
  local rows, stage_y = {}, {}
  for _, st in ipairs(STAGES) do stage_y[st] = {} end
  local names, figures = {}, {}
  for i, s in ipairs(as_list(ls)) do
    names[i] = tostring(s.id or i)
    if s.error then
      rows[i] = { names[i], s.amplitude * 1e3, s.frequency, s.load_amplitude * 1e-3, s.error }
      for _, st in ipairs(STAGES) do stage_y[st][i] = 0 / 0 end
    else
      rows[i] = { names[i], s.amplitude * 1e3, s.frequency, s.load_amplitude * 1e-3, s.input, s.output,
                  100 * s.efficiency, 100 * s.efficiency_with_source, s.tracking.amplitude_error * 1e3, s.tracking.phase_error }
      for _, st in ipairs(STAGES) do stage_y[st][i] = s.stages[st] end
      local d = series_of(s.result, { "t", "x_ref", "x", "F_external" }, { 1, 1e3, 1e3, 1e-3 })
      figures[#figures + 1] = { id = id .. "-tracking-" .. names[i], caption = title .. "load spectrum " .. names[i] ..
                    ": the rod against the command, and the load", plot = { xlabel = "t [s]", panels = {
                      { ylabel = "x [mm]", series = { { label = "command", x = d[1], y = d[2] }, { label = "rod", x = d[1], y = d[3] } } },
                      { ylabel = "F [kN]", series = { { label = "load", x = d[1], y = d[4] } } } } } }
    end
  end
  self:table { id = id, caption = title .. "load spectra, means over whole periods after the settling",
               header = { "test", "amplitude", "frequency", "load", "input", "output", "efficiency", "with source",
                          "amplitude error", "phase error" },
               units = { nil, "mm", "Hz", "kN", "W", "W", "%", "%", "mm", "rad" },
               format = { nil, "%.3g", "%.3g", "%.3g", "%.1f", "%.1f", "%.1f", "%.1f", "%.3f", "%.3f" }, rows = rows }
  for _, f in ipairs(figures) do self:figure(f) end
  local series = {}
  for _, st in ipairs(STAGES) do series[#series + 1] = { label = st, y = stage_y[st], style = "bars" } end
  self:figure { id = id .. "-losses", caption = title .. "the losses by stage per test",
                plot = { panels = { { ylabel = "mean loss [W]", categories = names, stacked = true, series = series } } } }
  return self
end

-- rep:velocity_steps(vs, opts): act:velocity_step's steps
function Report:velocity_steps(vs, opts)
  local id, title = prefix(opts, "velocity-steps")
  local rows, series, definition = {}, {}, nil
  for i, s in ipairs(as_list(vs)) do
    local name = tostring(s.id or i)
    definition = definition or s.definition
    if s.error then
      rows[i] = { name, s.from * 1e3, s.to * 1e3, s.load * 1e-3, s.error }
    else
      rows[i] = { name, s.from * 1e3, s.to * 1e3, s.load * 1e-3, s.response_time and s.response_time * 1e3 or "never",
                  s.terminal * 1e3, s.power_end }
      local d = series_of(s.result, { "t", "v" }, { 1, 1e3 })
      series[#series + 1] = { label = name, x = d[1], y = d[2] }
    end
  end
  self:table { id = id, caption = title .. "open-loop velocity steps; response time: " .. tostring(definition),
               header = { "step", "from", "to", "load", "response time", "terminal velocity", "power at the end" },
               units = { nil, "mm/s", "mm/s", "kN", "ms", "mm/s", "W" },
               format = { nil, "%.3g", "%.3g", "%.3g", "%.1f", "%.2f", "%.0f" }, rows = rows }
  if #series > 0 then
    self:figure { id = id, caption = title .. "the rod's velocity after the command step",
                  plot = { xlabel = "t [s]", panels = { { ylabel = "v [mm/s]", series = series } } } }
  end
  return self
end

-- rep:holding(h, opts): act:holding's forces
function Report:holding(h, opts)
  local id, title = prefix(opts, "holding")
  local rows, F, sim, eq, yang = {}, {}, {}, {}, {}
  for i, x in ipairs(as_list(h)) do
    F[i] = x.force * 1e-3
    sim[i] = x.loss or 0 / 0
    eq[i] = x.equilibrium and x.equilibrium.loss or 0 / 0
    yang[i] = x.yang and x.yang.loss or 0 / 0
    rows[i] = { F[i], x.error or x.loss, x.equilibrium_error or eq[i], yang[i], x.offset and x.offset * 1e3 or nil }
  end
  self:table { id = id, caption = title .. "the power lost holding a force at rest",
               header = { "force", "loss (simulated)", "equilibrium", "Yang eqs 36-37", "offset" },
               units = { "kN", "W", "W", "W", "mm" }, format = { "%.3g", "%.2f", "%.2f", "%.2f", "%.4f" }, rows = rows }
  self:figure { id = id, caption = title .. "holding loss against the force", plot = { xlabel = "force [kN]", panels = {
    { ylabel = "power loss [W]", series = { { label = "simulated", x = F, y = sim, style = "points" },
                                            { label = "equilibrium", x = F, y = eq },
                                            { label = "Yang eqs 36-37", x = F, y = yang } } } } } }
  return self
end

-- rep:mission(m, opts): eha.mission's segments and its loss breakdown
function Report:mission(m, opts)
  local id, title = prefix(opts, "mission")
  local rows = {}
  for i, sg in ipairs(m.segments) do
    rows[i] = { tostring(sg.id), sg.name, 100 * sg.share, sg.load, sg.speed, sg.error or sg.input, sg.output, sg.loss }
  end
  rows[#rows + 1] = { "mission", nil, 100, nil, nil, m.input, m.output, m.loss }
  self:table { id = id, caption = string.format("%smission: efficiency %.2f %%, %.2f %% with the source", title,
                                                100 * m.efficiency, 100 * m.efficiency_with_source),
               header = { "segment", "name", "share", "load", "speed", "input", "output", "loss" },
               units = { nil, nil, "%", nil, nil, "W", "W", "W" }, format = { nil, nil, "%.1f", nil, nil, "%.1f", "%.1f", "%.1f" },
               rows = rows }
  local terms, shares = {}, {}
  for name in pairs(m.shares) do terms[#terms + 1] = name end
  table.sort(terms, function(a, b) return m.shares[a] > m.shares[b] end)
  for i, name in ipairs(terms) do shares[i] = 100 * m.shares[name] end
  if #terms > 0 then
    self:figure { id = id .. "-losses", caption = title .. "each loss term's share of the mission's loss",
                  plot = { panels = { { ylabel = "share of the loss [%]", categories = terms,
                                        series = { { label = "mission", y = shares, style = "bars" } } } } } }
  end
  return self
end

-- rep:sensitivity(s, opts): eha.sensitivity's indices, a table and a bar panel per output
function Report:sensitivity(s, opts)
  local id, title = prefix(opts, "sensitivity")
  local outputs = {}
  for o in pairs(s) do outputs[#outputs + 1] = o end
  table.sort(outputs)
  local params = {}
  for p in pairs(s[outputs[1]] or {}) do params[#params + 1] = p end
  table.sort(params)
  local header, rows, panels = { "parameter" }, {}, {}
  for _, o in ipairs(outputs) do header[#header + 1] = o .. " mean"; header[#header + 1] = o .. " std" end
  for i, p in ipairs(params) do
    local row = { p }
    for _, o in ipairs(outputs) do row[#row + 1] = s[o][p].mean; row[#row + 1] = s[o][p].std end
    rows[i] = row
  end
  for k, o in ipairs(outputs) do
    if k > 6 then break end       -- a figure has at most 6 panels: the table has every output
    local mean, std = {}, {}
    for i, p in ipairs(params) do mean[i], std[i] = s[o][p].mean, s[o][p].std end
    panels[#panels + 1] = { ylabel = o, categories = params,
                            series = { { label = "mean", y = mean, style = "bars" }, { label = "std", y = std, style = "bars" } } }
  end
  self:table { id = id, caption = title .. "sensitivity indices (mean and standard deviation over the conditions)",
               header = header, format = "%.4g", rows = rows }
  self:figure { id = id, caption = title .. "sensitivity indices", plot = { panels = panels } }
  return self
end

return M
