-- chirp_unknown_field.lua -- signal.chirp with f0/f1 (not its names) lists the known fields
-- expect: exit 2
-- stderr: "from_frequency" "unknown field"
local eha = require "ehalab"
eha.signal.chirp { f0 = "1 Hz", f1 = "10 Hz", amplitude = "1 mm" }
