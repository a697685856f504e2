-- err_level2_table.lua -- error(t, 2) with a table: a table error has no level: the position is where error() was called
-- expect: exit 2
-- stderr: "err_level2_table.lua:4: (error object is a table value)"
local function f() error({}, 2) end
f()
