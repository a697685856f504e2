-- len_liar_map.lua -- a normalised pump map whose lists have a __len that
-- answers 2 while the arena is sized and 40 (1600 for z) when copied: the C
-- reader must size and copy from the same raw length (found: heap-buffer-overflow
-- write in copy_array, l_model.c, via load_map/load_pump)
-- expect: exit 2
-- stderr: "flow_map"
local eha = require "ehalab"
local spec = (require "act" ()):spec()
local function liar(t, small, big, nsmall)
  local n = 0
  return setmetatable(t, { __len = function() n = n + 1; if n <= nsmall then return small end return big end })
end
spec.pump.flow_map = { x = liar({0, 200}, 2, 40, 2), y = liar({0, 2.5e7}, 2, 40, 2), z = liar({0, 1, 2, 3}, 4, 1600, 0) }
eha.actuator(spec)
