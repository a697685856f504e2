-- ledger_table_nil.lua -- eha.ledger_table(nil): the message names ledger_table and the script line, not init.lua
-- expect: exit 2
-- stderr: "ehalab: ledger_table_nil.lua:7:" "ledger_table"
-- nostderr: "init.lua"
-- todo: new (h12corpus): "init.lua:58: attempt to index a nil value (local 'r')"
local eha = require "ehalab"
print(eha.ledger_table(nil))
