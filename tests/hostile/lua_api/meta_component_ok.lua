-- meta_component_ok.lua -- constructor-made components (with their metatable) build an actuator
-- expect: exit 0
-- stdout: "built" "fpvs"
local eha = require "ehalab"
local act = require "act" ()
print("built", act.architecture)
