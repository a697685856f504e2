-- nest_pcall_then_run.lua -- a refused nested run caught by pcall leaves the outer run intact, and runs after it work
-- expect: exit 0
-- stdout: "false" "outer ok"
local act = require "act" ()
local caught
local r = assert(act:run { command = function(t)
  if not caught then caught = tostring((pcall(act.step, act, { to = "1 mm" }))) end
  return 0.001 end, duration = "0.05 s" })
print(caught)
assert(act:step { to = "1 mm", duration = "0.05 s" })
print("outer ok")
