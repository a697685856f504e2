-- tests/sweep.t: a sweep slow enough for a few redraws of the progress bar
-- (4 runs of 0.15 s of CPU each); its one argument "off" sets progress = false.
local eha = require "ehalab"
local progress = nil                    -- the default: a bar when stderr is a terminal
if arg[1] == "off" then progress = false end
local s = eha.sweep {
  parameters = { { name = "a", values = { 1, 2, 3, 4 } } }, workers = 2, progress = progress,
  evaluate = function(x)
    local t0 = os.clock()
    while os.clock() - t0 < 0.15 do end
    return { y = x.a }
  end }
print("progress sweep done: " .. s.n .. " runs")
