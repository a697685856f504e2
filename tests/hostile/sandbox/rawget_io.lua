-- rawget_io.lua -- rawget(_G, "io") sees nil, not the library
-- expect: exit 0
-- stdout: "io is nil"
local eha = require "ehalab"
print("io is", tostring(rawget(_G, "io")))
