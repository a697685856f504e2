-- core_report_no_table.lua -- core._report(5): a type error at the line
-- expect: exit 2
-- stderr: "ehalab: core_report_no_table.lua:5:" "table"
local core = require "ehalab.core"
core._report(5)
