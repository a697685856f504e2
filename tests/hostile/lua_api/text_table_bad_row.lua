-- text_table_bad_row.lua -- eha.text_table with a row that is a number: the message names text_table, the row and the script line
-- expect: exit 2
-- stderr: "ehalab: text_table_bad_row.lua:6:" "text_table"
-- (a defect found by the corpus, fixed)
local eha = require "ehalab"
print(eha.text_table { { "a" }, 5 })
