-- Two sweeps for tests/sweep.t's shard, merge and GNU parallel cases, run
-- with `ehalab run` (and --shard K/N): a Latin hypercube with a failing run
-- and a grid over Frischemeier's EHA-SM (a real actuator, settling time and
-- peak current against pump displacement and controller gain), each
-- written to JSON and CSV under --out.  Its one argument "seed=S" changes
-- the hypercube's seed (a part of another sweep, for merge to refuse).
local eha = require "ehalab"
local sm = require "frischemeier_eha_sm"

local seed = 1
for _, a in ipairs(arg) do seed = tonumber(a:match("^seed=(%d+)$")) or seed end

local lhs = eha.sweep {
  design = "lhs", samples = 10, seed = seed, progress = false,
  parameters = { { name = "pump.displacement", range = { "1.5 cm3/rev", "3 cm3/rev" } },
                 { name = "k", range = { 0, 1 } } },
  evaluate = function(x, i)
    if i == 7 then error("run 7 fails on purpose") end
    return { y = x["pump.displacement"] * 1e6 + x.k, i2 = i * i, third = 1 / 3 }
  end }
assert(lhs:write_json("lhs.json"))
assert(lhs:write_csv("lhs.csv"))

local D0 = sm.actuator:spec().pump.displacement
local grid = eha.sweep {
  progress = false,
  parameters = { { name = "pump.displacement", values = { 0.8 * D0, D0, 1.2 * D0 } },
                 { name = "control.kp", values = { 0.8, 1 } } },
  evaluate = function(x)
    local r = assert(sm.actuator:with(x):step { to = "5 mm", duration = "0.6 s", dt = "1 ms" })
    return { settling_time = r.metrics.settling_time, peak_current = r:max("i_motor") }
  end }
assert(grid:write_json("grid.json"))
assert(grid:write_csv("grid.csv"))

local function shard(s) return s.shard and (s.shard[1] .. "/" .. s.shard[2]) or "none" end
print(string.format("lhs %s: %d of %d runs, %d failed, shard %s", lhs.id, #lhs.runs, lhs.n, lhs.failed, shard(lhs)))
local idx = {}
for _, r in ipairs(lhs.runs) do idx[#idx + 1] = r.index end
print("lhs runs: " .. table.concat(idx, " "))
print(string.format("grid %s: %d of %d runs, shard %s", grid.id, #grid.runs, grid.n, shard(grid)))
