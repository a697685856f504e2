-- coroutine_run.lua -- a run inside a coroutine works like one outside
-- expect: exit 0
-- stdout: "ok true"
local eha = require "ehalab"
local act = require "act" ()
local r = coroutine.wrap(function() return act:step { to = "1 mm", duration = "0.05 s" } end)()
print("ok", r.ok)
