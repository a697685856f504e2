-- with_component_as_param.lua -- act:with{load = {...}}: a component, not a parameter, with the way to write it
-- expect: exit 2
-- stderr: "load.<parameter>"
local eha = require "ehalab"
local act = require "act" ()
act:with { load = { mass = "1 kg" } }
