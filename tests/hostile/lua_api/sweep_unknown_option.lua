-- sweep_unknown_option.lua -- eha.sweep with an unknown option lists the known ones
-- expect: exit 2
-- stderr: "sweep"
local eha = require "ehalab"
eha.sweep { parameters = {}, run = print }
