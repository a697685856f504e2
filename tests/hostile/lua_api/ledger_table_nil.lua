-- ledger_table_nil.lua -- eha.ledger_table(nil): the message names ledger_table and the script line, not init.lua
-- expect: exit 2
-- stderr: "ehalab: ledger_table_nil.lua:7:" "ledger_table"
-- nostderr: "attempt to index"
-- (a defect found by the corpus, fixed)
local eha = require "ehalab"
print(eha.ledger_table(nil))
