-- index_map_normalised.lua -- a normalised map (as act:spec() gives it) out of order: 1-based
-- expect: exit 2
-- stderr: "[3] = 20 follows [2] = 50"
local eha = require "ehalab"
local fm = { x = { 0, 50, 20 }, y = { 0, 2.5e7 }, z = { 0, 0, 1, 1, 2, 2 } }
local tm = { x = { 0, 200 }, y = { 0, 2.5e7 }, z = { 0, 10, 0, 10 } }
local pm = eha.pump.map { displacement = "9.94 cm3/rev", flow_map = fm, torque_map = tm }
