-- long_utf8_symbol.lua -- a long symbol of multibyte letters (suggest() buffer, issue 12)
-- expect: exit 2
-- stderr: "area" "unit"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder { area = "1 " .. ("\u{3bc}"):rep(300) .. "m2", stroke = "0.1 m", line_volume = "1e-3 m3" }
print("built", c.area)
