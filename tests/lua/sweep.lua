-- eha.sweep: the three designs (grid order, list, the Latin hypercube's
-- strata and seeds), the result and its columns, failing runs, workers = 2
-- against workers = 1, the print order of the workers, bad input, and
-- Frischemeier's EHA-SM swept over the pump displacement.  Run by
-- tests/sweep.t with `ehalab test`, the examples beside it; it writes
-- w1.json/w1.csv and w2.json/w2.csv, which sweep.t compares byte for byte.
local eha = require "ehalab"
local test = require "ehalab.test"

local function err_of(opts)
  local ok, e = pcall(function() return eha.sweep(opts) end)
  if ok then return "(no error)" end
  return tostring(e)
end

local function has(t, id, what, msg, frag)
  t:truth(id, what .. ": " .. frag, msg:find(frag, 1, true) ~= nil and msg:find("sweep.lua:", 1, true) ~= nil, msg)
end

local function same_list(a, b)
  if #a ~= #b then return false end
  for i = 1, #a do if a[i] ~= b[i] then return false end end
  return true
end

test.procedure("sweep: grid", function(t)
  local seen = {}
  local s = eha.sweep {
    parameters = { { name = "pump.displacement", values = { "2 cm3/rev", "3 cm3/rev" } },
                   { name = "gain", range = { 1, 2 } } },
    samples = 3, workers = 1,
    evaluate = function(x, i)
      seen[#seen + 1] = i
      return { product = x["pump.displacement"] * x.gain, i = i }
    end }
  t:near("SW-GRID-N", "grid: n = 2 values x 3 samples", s.n, 6, 0)
  t:truth("SW-GRID-IDX", "evaluate gets the index 1..6, in order with workers = 1", same_list(seen, { 1, 2, 3, 4, 5, 6 }))
  -- first parameter slowest: runs 1-3 at 2 cm3/rev, the gain 1, 1.5, 2
  local D = s:column("pump.displacement")
  local g = s:column("gain")
  local d2 = 2e-6 / (2 * math.pi)
  t:near("SW-GRID-SI", "values with units in SI: 2 cm3/rev = 2e-6/(2 pi) m^3/rad", D[1], d2, 1e-20)
  t:truth("SW-GRID-ORDER", "first parameter slowest", D[1] == D[3] and D[4] ~= D[3] and g[1] == 1 and g[2] == 1.5
          and g[3] == 2 and g[4] == 1, table.concat(g, " "))
  t:near("SW-GRID-OUT", "run 6's output: 3 cm3/rev x 2", s.runs[6].outputs.product, 2 * 3e-6 / (2 * math.pi), 1e-18)
  t:truth("SW-GRID-FIELDS", "parameters, outputs (sorted), design, failed 0, no shard",
          same_list(s.parameters, { "pump.displacement", "gain" }) and same_list(s.outputs, { "i", "product" })
          and s.design == "grid" and s.failed == 0 and s.shard == nil and s.workers == 1)
  t:truth("SW-GRID-ID", "the id is 16 hex digits", s.id:match("^%x+$") ~= nil and #s.id == 16, s.id)
  t:truth("SW-GRID-RUNS", "runs[i] has index, values and outputs, no error",
          s.runs[2].index == 2 and s.runs[2].values.gain == 1.5 and s.runs[2].error == nil and s.runs[2].outputs.i == 2)
  t:truth("SW-GRID-COLIDX", "column('index')", same_list(s:column("index"), { 1, 2, 3, 4, 5, 6 }))
  local ok, msg = pcall(s.column, s, "nope")
  t:truth("SW-GRID-COLBAD", "an unknown column names the columns there are", not ok and
          tostring(msg):find("no column 'nope' (index; parameters: pump.displacement, gain; outputs: i, product)", 1, true) ~= nil,
          tostring(msg))
  local s2 = eha.sweep { parameters = { { name = "pump.displacement", values = { "2 cm3/rev", "3 cm3/rev" } },
                                        { name = "gain", range = { 1, 2 } } },
                         samples = 3, evaluate = function() return {} end }
  t:truth("SW-GRID-SAMEID", "the same design gives the same id (whatever evaluate does)", s2.id == s.id)
  t:truth("SW-GRID-TOSTRING", "tostring", tostring(s):find("grid, 6 runs, 0 failed", 1, true) ~= nil, tostring(s))
end)

test.procedure("sweep: list", function(t)
  local s = eha.sweep { design = "list",
    parameters = { { name = "a", values = { 1, 2, 3 } }, { name = "b", values = { "10 mm", "20 mm", "30 mm" } } },
    evaluate = function(x) return { sum = x.a + x.b } end }
  t:near("SW-LIST-N", "list: n = the length of the lists", s.n, 3, 0)
  t:near("SW-LIST-PAIR", "run 2 takes the 2nd value of each: 2 + 0.02", s.runs[2].outputs.sum, 2.02, 1e-15)
end)

test.procedure("sweep: Latin hypercube", function(t)
  local n = 20
  local function lhs(seed)
    return eha.sweep { design = "lhs", samples = n, seed = seed,
      parameters = { { name = "x", range = { -1, 3 } }, { name = "y", range = { "1 bar", "5 bar" } } },
      evaluate = function(v) return { r = v.x * v.y } end }
  end
  local s = lhs(nil)
  local ok = true
  for _, p in ipairs { { "x", -1, 3 }, { "y", 1e5, 5e5 } } do
    local hits = {}
    for _, v in ipairs(s:column(p[1])) do
      local k = math.floor((v - p[2]) / (p[3] - p[2]) * n)
      if v < p[2] or v > p[3] then ok = false end
      hits[k] = (hits[k] or 0) + 1
    end
    for k = 0, n - 1 do if hits[k] ~= 1 then ok = false end end
  end
  t:truth("SW-LHS-STRATA", "each of the 20 strata of each parameter holds exactly one point", ok)
  local same, other = lhs(1), lhs(2)
  t:truth("SW-LHS-SEED1", "no seed is seed 1: the same points, the same id", same_list(s:column("x"), same:column("x"))
          and same_list(s:column("y"), same:column("y")) and s.id == same.id and s.seed == 1)
  local moved = 0
  for i, v in ipairs(other:column("x")) do if v ~= s:column("x")[i] then moved = moved + 1 end end
  t:truth("SW-LHS-SEED2", "seed 2 gives other points and another id", moved == n and other.id ~= s.id,
          string.format("%d of %d moved", moved, n))
end)

-- outputs in first-seen order: run 1 gives b, run 2 gives a and c, run 4 fails
-- (an error), run 5 returns a string, run 6 a number key, run 7 not a table
local function mixed(x, i)
  if i == 4 then error("run 4 fails on purpose") end
  if i == 5 then return { b = "fast" } end
  if i == 6 then return { 1, 2 } end
  if i == 7 then return 42 end
  if i == 8 then return { b = 0 / 0 } end
  if i == 1 then return { b = x.u } end
  print(string.format("run %d prints", i))
  return { c = i, a = x.u * 2, b = x.u }
end

test.procedure("sweep: failing runs, and workers = 2 as workers = 1", function(t)
  local opts = { parameters = { { name = "u", range = { 0, 1 } } }, samples = 10, evaluate = mixed }
  opts.workers = 1
  local s1 = eha.sweep(opts)
  opts.workers = 2
  local s2 = eha.sweep(opts)
  t:near("SW-FAIL-N", "5 of 10 runs failed", s1.failed, 5, 0)
  t:truth("SW-FAIL-ORDER", "outputs united in first-seen order: b (run 1), then a, c (run 2, by name)",
          same_list(s1.outputs, { "b", "a", "c" }), table.concat(s1.outputs, ","))
  local e = s1.runs
  t:truth("SW-FAIL-MSG", "an error with its file:line", e[4].error ~= nil and
          e[4].error:find("sweep.lua:%d+: run 4 fails on purpose") ~= nil, tostring(e[4].error))
  t:truth("SW-FAIL-STR", "a string output names the key", e[5].error and
          e[5].error:find("sweep.lua:%d+: output 'b' is a string, not a number") ~= nil, tostring(e[5].error))
  t:truth("SW-FAIL-KEY", "a number key", e[6].error and e[6].error:find("evaluate returned a number key: outputs are named", 1, true)
          ~= nil, tostring(e[6].error))
  t:truth("SW-FAIL-TBL", "not a table", e[7].error and e[7].error:find("evaluate returned a number, not a table of named numbers",
          1, true) ~= nil, tostring(e[7].error))
  t:truth("SW-FAIL-NAN", "a NaN output", e[8].error and e[8].error:find("output 'b' = nan is not a finite number", 1, true)
          ~= nil or e[8].error:find("output 'b' = -nan is not a finite number", 1, true) ~= nil, tostring(e[8].error))
  t:truth("SW-FAIL-REST", "the other runs have their outputs", e[9].outputs.c == 9 and e[10].outputs.a == 2 and
          next(e[4].outputs) == nil)
  t:near("SW-W2-WORKERS", "workers = 2 ran on 2 processes", s2.workers, 2, 0)
  local same = s1.id == s2.id and s1.failed == s2.failed and same_list(s1.outputs, s2.outputs)
  for i = 1, 10 do
    local a, b = s1.runs[i], s2.runs[i]
    same = same and a.index == b.index and a.error == b.error and a.values.u == b.values.u
    for _, k in ipairs(s1.outputs) do same = same and a.outputs[k] == b.outputs[k] end
  end
  t:truth("SW-W2-SAME", "workers = 2: every run, output and message as with workers = 1", same)
  assert(s1:write_json("w1.json") and s1:write_csv("w1.csv"))
  assert(s2:write_json("w2.json") and s2:write_csv("w2.csv"))
  local c = s2:column("a")
  t:truth("SW-COL-NAN", "column: NaN where a run has no such output", c[1] ~= c[1] and c[2] == 2 * s2.runs[2].values.u)
end)

test.procedure("sweep: a sweep inside evaluate", function(t)
  local s = eha.sweep { parameters = { { name = "n", values = { 2, 3 } } }, workers = 2,
    evaluate = function(x)
      local inner = eha.sweep { parameters = { { name = "k", values = { 1, 2, 3 } } }, workers = 2,
                                evaluate = function(y) return { v = y.k * x.n } end }
      local sum = 0
      for _, v in ipairs(inner:column("v")) do sum = sum + v end
      return { sum = sum, inner_workers = inner.workers }
    end }
  t:truth("SW-NEST", "inner sweeps run in the worker, one process each: sums 12 and 18",
          s.runs[1].outputs.sum == 12 and s.runs[2].outputs.sum == 18 and s.runs[2].outputs.inner_workers == 1)
end)

test.procedure("sweep: bad input", function(t)
  local f = function(x) return { y = 1 } end
  local a = { name = "a", values = { 1, 2 } }
  has(t, "SW-BAD-DESIGN", "unknown design", err_of { design = "sobol", parameters = { a }, evaluate = f },
      "sweep: design = 'sobol' is not a design: \"grid\" (full factorial), \"list\" (the i-th values together) or \"lhs\"")
  has(t, "SW-BAD-EMPTY", "empty parameter list", err_of { parameters = {}, evaluate = f }, "sweep: 'parameters' is empty")
  has(t, "SW-BAD-NOPAR", "no parameters", err_of { evaluate = f }, "sweep: 'parameters' is required")
  has(t, "SW-BAD-KEYED", "parameters keyed by name", err_of { parameters = { a = { 1, 2 } }, evaluate = f },
      "'parameters' must be an ordered list { { name = \"pump.displacement\", values = {...} }, ... }: it has the key 'a'")
  has(t, "SW-BAD-OUTSIDE", "a value outside its range",
      err_of { parameters = { { name = "a", values = { 1, "5 mm", 12 }, range = { 0, 10 } } }, evaluate = f },
      "sweep: parameter 'a': value 3 of 3 = 12 (SI) is outside its range [0, 10]")
  has(t, "SW-BAD-ORDER", "lo >= hi", err_of { parameters = { { name = "a", range = { 3, 1 } } }, samples = 3, evaluate = f },
      "sweep: parameter 'a': range lo = 3 must be < hi = 1 (SI)")
  has(t, "SW-BAD-SAMPLES", "samples < 2 for a grid range",
      err_of { parameters = { { name = "r", range = { 0, 1 } } }, samples = 1, evaluate = f },
      "sweep: parameter 'r' has a range: design 'grid' needs samples >= 2 points per range, got samples = 1")
  has(t, "SW-BAD-NOSAMPLES", "a grid range without samples",
      err_of { parameters = { { name = "r", range = { 0, 1 } } }, evaluate = f }, "(samples is not given)")
  has(t, "SW-BAD-LIST", "list lengths that differ",
      err_of { design = "list", parameters = { a, { name = "b", values = { 1, 2, 3 } } }, evaluate = f },
      "sweep: design 'list': parameter 'b' has 3 values, parameter 'a' has 2")
  has(t, "SW-BAD-LHSVAL", "lhs with values", err_of { design = "lhs", samples = 4, parameters = { a }, evaluate = f },
      "sweep: parameter 'a' has values: design 'lhs' draws from range = { lo, hi }")
  has(t, "SW-BAD-MAX", "more than 10^7 runs",
      err_of { parameters = { { name = "x", range = { 0, 1 } }, { name = "y", range = { 0, 1 } } }, samples = 5000, evaluate = f },
      "sweep: the grid of 5000 x 5000 = 2.5e+07 runs is more than the 10000000 a sweep may have")
  has(t, "SW-BAD-LHSMAX", "lhs samples beyond 10^7",
      err_of { design = "lhs", parameters = { { name = "x", range = { 0, 1 } } }, samples = 20000000, evaluate = f },
      "sweep: samples = 20000000 must be the number of points, a whole number from 1 to 10000000")
  has(t, "SW-BAD-DIM", "values of different dimensions",
      err_of { parameters = { { name = "a", values = { "1 mm", "2 s" } } }, evaluate = f },
      "sweep: parameter 'a': value 2 '2 s' has another dimension than '1 mm'")
  has(t, "SW-BAD-UNIT", "an unknown unit", err_of { parameters = { { name = "a", values = { "1 furlong" } } }, evaluate = f },
      "sweep: parameter 'a': value 1: ")
  has(t, "SW-BAD-RANGE3", "a range of three values",
      err_of { parameters = { { name = "a", range = { 0, 1, 2 } } }, samples = 2, evaluate = f },
      "sweep: parameter 'a': 'range' must be { lo, hi }: two values and nothing else")
  has(t, "SW-BAD-NAME", "a parameter without a name", err_of { parameters = { { values = { 1 } } }, evaluate = f },
      "sweep: parameter 1: 'name' must be a string such as \"pump.displacement\", got a nil")
  has(t, "SW-BAD-TWICE", "a name twice", err_of { parameters = { a, a }, evaluate = f },
      "sweep: parameter 'a' is given twice (parameters 1 and 2)")
  has(t, "SW-BAD-PKEY", "an unknown key of a parameter",
      err_of { parameters = { { name = "a", value = { 1 } } }, evaluate = f }, "unknown option 'value' (did you mean 'values'?)")
  has(t, "SW-BAD-EVAL", "evaluate missing", err_of { parameters = { a } },
      "sweep: 'evaluate' must be a function(values, index) returning { output = number, ... }, got a nil")
  has(t, "SW-BAD-WORKERS", "workers out of range", err_of { parameters = { a }, evaluate = f, workers = -1 },
      "sweep: workers = -1 must be the number of processes (0: one per core), a whole number from 0 to 1024")
  has(t, "SW-BAD-SEED", "a seed that is not whole", err_of { parameters = { a }, evaluate = f, seed = 1.5 },
      "sweep: seed = 1.5 must be the seed of the lhs design, a whole number from 0 to 9007199254740992")
  has(t, "SW-BAD-PROGRESS", "progress not a boolean", err_of { parameters = { a }, evaluate = f, progress = "yes" },
      "sweep: progress must be true, false or nil (a bar on a terminal), got a string")
  has(t, "SW-BAD-KEY", "an unknown option", err_of { parameters = { a }, evaluate = f, sample = 3 },
      "unknown option 'sample' (did you mean 'samples'?)")
  has(t, "SW-BAD-UNUSED", "samples no range uses", err_of { parameters = { a }, evaluate = f, samples = 3 },
      "sweep: samples = 3 is not used: no parameter of design 'grid' has a range without values")
end)

test.procedure("sweep: Frischemeier's EHA-SM, settling time against the pump displacement", function(t)
  -- P control with a fixed voltage gain: the loop gain K_v = K_DC D/(K_M A)
  -- is proportional to the displacement D, and the loop is nearly first
  -- order (the example's comment), so the 2 % settling time is about
  -- ln(50)/K_v: inversely proportional to D.  At the example's D0 K_v = 15
  -- 1/s, ln(50)/15 = 0.261 s; the motor's speed lag and the PWM add a few
  -- per cent (0.28 s measured at D0).
  local sm = require "frischemeier_eha_sm"
  local D0 = sm.actuator:spec().pump.displacement
  local s = eha.sweep {
    parameters = { { name = "pump.displacement", values = { 0.6 * D0, 0.8 * D0, D0, 1.2 * D0 } } },
    evaluate = function(x)
      local r = assert(sm.actuator:with(x):step { to = "5 mm", duration = "1 s", dt = "1 ms" })
      return { settling_time = r.metrics.settling_time, overshoot = r.metrics.overshoot }
    end }
  t:near("SW-SM-RUNS", "every step simulated", s.failed, 0, 0)
  local ts, D = s:column("settling_time"), s:column("pump.displacement")
  t:truth("SW-SM-MONO", "settling time falls as the displacement grows (higher loop gain)",
          ts[1] > ts[2] and ts[2] > ts[3] and ts[3] > ts[4],
          string.format("%.4f %.4f %.4f %.4f s", ts[1], ts[2], ts[3], ts[4]))
  local lo, hi = math.huge, 0
  for i = 1, 4 do
    local k = ts[i] * D[i] / D0           -- t_s scaled to D0: constant when t_s ~ 1/D
    lo, hi = math.min(lo, k), math.max(hi, k)
  end
  t:max("SW-SM-INV", "t_s D/D0 constant within 3 % over 0.6..1.2 D0 (t_s ~ 1/K_v ~ 1/D)", hi / lo - 1, 0.03)
  t:near("SW-SM-FIRST", "t_s at D0 near the first-order ln(50)/K_v = 0.261 s (within 15 %)", ts[3], math.log(50) / 15,
         0.15 * math.log(50) / 15)
  t:max("SW-SM-OVS", "no overshoot beyond 1 % at any displacement", math.max(table.unpack(s:column("overshoot"))), 1)
end)
