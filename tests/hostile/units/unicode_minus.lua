-- unicode_minus.lua -- a Unicode minus sign before the number
-- expect: exit 2
-- stderr: "does not start with a number"
local eha = require "ehalab"
local l = eha.load { mass = 1, force = "\u{2212}5 N" }
