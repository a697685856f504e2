-- text_table_bad_row.lua -- eha.text_table with a row that is a number: the message names text_table, the row and the script line
-- expect: exit 2
-- stderr: "ehalab: text_table_bad_row.lua:6:" "text_table"
-- todo: new (h12corpus): "attempt to index a nil value" from lua/ehalab/init.lua, no function, no script line
local eha = require "ehalab"
print(eha.text_table { { "a" }, 5 })
