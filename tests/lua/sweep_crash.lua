-- tests/sweep.t (with --trust): the worker evaluating run 2 exits in the
-- middle of it; the run is recorded as failed, the sweep goes on.
local eha = require "ehalab"
local s = eha.sweep {
  parameters = { { name = "a", values = { 1, 2, 3, 4, 5 } } }, workers = 2, progress = false,
  evaluate = function(x, i)
    if i == 2 then os.exit(3) end
    return { y = 10 * x.a }
  end }
for _, r in ipairs(s.runs) do print(r.index, r.outputs.y, r.error) end
print("failed " .. s.failed)
