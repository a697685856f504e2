-- dim_bands_sse_seconds.lua -- step_bands with steady_state_error = "1 s": refused
-- expect: exit 2
-- cmd: test
-- stdout: "steady_state_error = \"1 s\" is in s, it must be a length"
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
test.procedure("p", function(t)
  t:step_bands(act, { id = "B", shares = { 0.05 }, limits = { steady_state_error = "1 s" } })
end)
