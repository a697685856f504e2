-- err_table_position.lua -- error({...}) keeps the position where it was raised
-- expect: exit 2
-- stderr: "err_table_position.lua:5: (error object is a table value)"
local x = 1
error({ code = 3 })
