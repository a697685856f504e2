-- index_component.lua -- a component table whose parameters come through __index
-- expect: exit 2
-- stderr: "cylinder"
-- nostdout: "built"
local eha = require "ehalab"
local c = eha.cylinder(setmetatable({}, { __index = { area = "23.72 cm2", stroke = "0.1 m", line_volume = "1e-3 m3" } }))
print("built")
