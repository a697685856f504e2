-- index_viscosity_table.lua -- a viscosity table out of order: 1-based indices in the message
-- expect: exit 2
-- stderr: "[3] = 290 follows [2] = 300"
-- nostderr: "follows [1]"
local eha = require "ehalab"
local f = eha.fluid { viscosity_table = { temperature = { 280, 300, 290 }, viscosity = { 0.08, 0.03, 0.05 } } }
