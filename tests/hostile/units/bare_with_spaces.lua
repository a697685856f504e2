-- bare_with_spaces.lua -- a bare number with blanks around it
-- expect: exit 0
-- stdout: "0.0023"
local eha = require "ehalab"
local c = eha.cylinder { area = "  2.3e-3  ", stroke = "0.1 m", line_volume = "1e-3 m3" }
print(c.area)
