-- int_workers_wrap.lua -- 2^32 + 1 workers must not become 1
-- expect: exit 2
-- stderr: "workers"
local eha = require "ehalab"
local act = require "act" ()
local r = act:velocity_step { to = "10 mm/s", workers = 2^32 + 1 }
