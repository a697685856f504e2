-- error_table.lua -- error() with a table value keeps the location (issue 12)
-- expect: exit 2
-- stderr: "ehalab: error_table.lua:5:" "table"
local eha = require "ehalab"
local function f() error({ code = 7 }) end
f()
