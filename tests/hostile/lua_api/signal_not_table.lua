-- signal_not_table.lua -- eha.signal.step(5)
-- expect: exit 2
-- stderr: "signal.step" "table"
-- nostderr: "bad argument #"
local eha = require "ehalab"
local s = eha.signal.step(5)
