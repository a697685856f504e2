-- key_nul_with_path.lua -- act:with with a NUL in a path
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local act = require "act" ()
local a2 = act:with { ["cylinder.area\0junk"] = "30 cm2" }
