-- degc_whole_unit.lua -- 40 degC is 313.15 K
-- expect: exit 0
-- stdout: "313.15"
local eha = require "ehalab"
print(eha.units.si("40 degC", "K"))
