-- format_number_roundtrip.lua -- eha.format_number gives digits that read back exactly, also for awkward doubles
-- expect: exit 0
-- stdout: "all exact"
local eha = require "ehalab"
for _, x in ipairs{0.1, 1/3, 2^-1074, 1.7976931348623157e308, -0.0, 123456789012345678} do
  local s = eha.format_number(x)
  assert(tonumber(s) == x, s)
end
print("all exact")
