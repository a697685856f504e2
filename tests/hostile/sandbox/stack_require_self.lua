-- stack_require_self.lua -- a module that requires itself: an error, not a hang
-- expect: exit 2
-- stderr: "selfmod"
-- setup: printf 'require "selfmod"\n' > selfmod.lua
-- present: selfmod.lua
-- time: 20
require "selfmod"
