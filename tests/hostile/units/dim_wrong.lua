-- dim_wrong.lua -- a length where an area is expected names the parameter and both dimensions
-- expect: exit 2
-- stderr: "cylinder" "area" "length" "area"
-- stderr: "dim_wrong.lua:6:"
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm", stroke = "0.1 m", line_volume = "1e-3 m3" }
