-- tests/sweep.t: a sweep whose run 3 never ends, on 2 workers (or "here":
-- workers = 1).  Only --time-limit, Ctrl-C or the parent's death stop it.
local eha = require "ehalab"
print("sweep starts")
eha.sweep {
  parameters = { { name = "a", values = { 1, 2, 3, 4 } } }, workers = arg[1] == "here" and 1 or 2, progress = false,
  evaluate = function(x, i)
    if i == 3 then while true do end end
    return { y = x.a }
  end }
print("not reached")
