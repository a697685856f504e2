-- eha.sensitivity: Yang's sample-based index (Yang 2024, section 4.3) on
-- pure Lua outputs with known difference quotients (no simulation), the
-- mean and standard deviation over conditions, the bad inputs and their
-- messages, and one real case on Frischemeier's EHA-SM.  Run by
-- tests/sensitivity.t with the examples beside it.
local eha = require "ehalab"
local test = require "ehalab.test"

-- the message of a failing call, raised from this file (lx_error blames the caller's line)
local function err_of(opts)
  local ok, e = pcall(function() return eha.sensitivity(opts) end)
  if ok then return "(no error)" end
  return tostring(e)
end

local function has(t, id, what, msg, frag)
  t:truth(id, what .. ": " .. frag, msg:find(frag, 1, true) ~= nil and msg:find("sensitivity.lua:", 1, true) ~= nil, msg)
end

test.procedure("sensitivity: known difference quotients", function(t)
  local calls, mid_b, b_at_a = 0, nil, {}
  local r = eha.sensitivity {
    parameters = { a = { 2, 6 }, b = { "1 mm", "3 mm" }, c = { 0, 1 } },
    evaluate = function(x, cond)
      calls = calls + 1
      b_at_a[#b_at_a + 1] = x.b
      local u = x.c                               -- c is already on [0, 1]
      return { lin = 1 + 3 * x.a, len = x.b, quad = 1 + u * u, flat = 5, nocond = cond == nil and 1 or 0 }
    end }
  -- linear y = 1 + 3 a on [2, 6]: every quotient over the normalised a is 3 * 4 = 12, mean 13
  t:near("SENS-LIN", "linear: index of 1 + 3a to a on [2, 6] = 12/13", r.lin.a.mean, 12 / 13, 1e-12)
  -- a range with units, in SI: y = b on [1 mm, 3 mm]: quotient 2e-3, mean 2e-3
  t:near("SENS-UNITS", "a range with units: index of b to b = 1", r.len.b.mean, 1, 1e-12)
  -- quadratic y = 1 + u^2, n = 5: averaged quotient 1, sample mean 1 + 9/24
  t:near("SENS-QUAD", "quadratic: index of 1 + u^2 to u, n = 5, = 1/1.375", r.quad.c.mean, 1 / 1.375, 1e-12)
  t:truth("SENS-FLAT", "a parameter with no effect: index 0 exactly", r.flat.a.mean == 0 and r.lin.b.mean == 0
          and r.quad.a.mean == 0, string.format("%g %g %g", r.flat.a.mean, r.lin.b.mean, r.quad.a.mean))
  t:near("SENS-CALLS", "evaluations: 3 parameters x 5 samples (default)", calls, 15, 0)
  t:truth("SENS-NOCOND", "without conditions: evaluate gets no condition, std 0, one per_condition entry",
          r.nocond.a.mean == 0 and r.lin.a.std == 0 and #r.lin.a.per_condition == 1
          and r.lin.a.per_condition[1] == r.lin.a.mean)
  -- while a varies (calls 1..5, parameters in name order) b stays at its middle, 2 mm in SI
  t:near("SENS-BASE", "the other parameters at the middle of their range (SI)", b_at_a[3], 2e-3, 1e-15)
  t:near("SENS-BASE-END", "... and b itself reaches hi at its last sample", b_at_a[10], 3e-3, 1e-15)
end)

test.procedure("sensitivity: conditions", function(t)
  -- y = 1 + c a on [0, 1]: quotient c, mean 1 + c/2, index 2c/(2 + c): 0.5, 1, 1.5 for c = 2/3, 2, 6
  local r = eha.sensitivity {
    parameters = { a = { 0, 1 } }, samples = 9, conditions = { 2 / 3, 2, 6 },
    evaluate = function(x, c) return { y = 1 + c * x.a } end }
  local e = r.y.a
  t:near("SENS-COND-1", "condition 1 (c = 2/3): index 0.5", e.per_condition[1], 0.5, 1e-12)
  t:near("SENS-COND-3", "condition 3 (c = 6): index 1.5", e.per_condition[3], 1.5, 1e-12)
  t:near("SENS-COND-MEAN", "mean over the conditions: 1", e.mean, 1, 1e-12)
  t:near("SENS-COND-STD", "standard deviation over the conditions (m - 1): 0.5", e.std, 0.5, 1e-12)
  -- conditions may be tables (e.g. an oil temperature with its viscosity, Yang's Table 22)
  local oils = { { T = -40, nu = 390.924e-6 }, { T = 40, nu = 13.928e-6 } }
  local r2 = eha.sensitivity { parameters = { q = { 0, 12 } }, samples = 3, conditions = oils,
    evaluate = function(x, oil) return { loss = oil.nu * (1 + x.q) } end }
  t:near("SENS-COND-TABLE", "conditions as tables: index of nu (1 + q) to q on [0, 12] = 12/7 in each",
         r2.loss.q.per_condition[2], 12 / 7, 1e-12)
  t:near("SENS-COND-SAME", "... the same for both oils: std 0", r2.loss.q.std, 0, 1e-12)
end)

test.procedure("sensitivity: bad input", function(t)
  local f = function(x) return { y = 1 + x.a } end
  has(t, "SENS-BAD-EMPTY", "empty parameters", err_of { parameters = {}, evaluate = f }, "'parameters' is empty")
  has(t, "SENS-BAD-NOPAR", "no parameters", err_of { evaluate = f }, "'parameters' is required")
  has(t, "SENS-BAD-ORDER", "lo >= hi", err_of { parameters = { a = { 3, 3 } }, evaluate = f },
      "parameter 'a': lo = 3 must be < hi = 3")
  has(t, "SENS-BAD-INF", "a non-finite bound", err_of { parameters = { a = { 0, 1 / 0 } }, evaluate = f },
      "parameter 'a': hi = inf is not a finite number")
  has(t, "SENS-BAD-NAN", "a NaN bound", err_of { parameters = { a = { 0 / 0, 1 } }, evaluate = f },
      "parameter 'a': lo = ")
  has(t, "SENS-BAD-NAN-VALUE", "... a NaN bound, the value", err_of { parameters = { a = { 0 / 0, 1 } }, evaluate = f },
      "nan is not a finite number")
  has(t, "SENS-BAD-DIM", "bounds of different dimensions", err_of { parameters = { a = { "1 mm", "2 s" } }, evaluate = f },
      "parameter 'a': lo '1 mm' and hi '2 s' have different dimensions")
  has(t, "SENS-BAD-RANGE", "a range that is not { lo, hi }", err_of { parameters = { a = 1 }, evaluate = f },
      "parameter 'a': the range must be a table { lo, hi }, got a number")
  has(t, "SENS-BAD-RANGE3", "a range of three values", err_of { parameters = { a = { 0, 1, 2 } }, evaluate = f },
      "parameter 'a': the range must be { lo, hi }: two values and nothing else")
  has(t, "SENS-BAD-SAMPLES", "samples < 2", err_of { parameters = { a = { 0, 1 } }, samples = 1, evaluate = f },
      "samples = 1 must be >= 2")
  has(t, "SENS-BAD-SAMPLES-FRAC", "samples not whole", err_of { parameters = { a = { 0, 1 } }, samples = 2.5, evaluate = f },
      "samples = 2.5 must be a whole number >= 2")
  has(t, "SENS-BAD-EVAL", "evaluate not a function", err_of { parameters = { a = { 0, 1 } }, evaluate = 3 },
      "'evaluate' must be a function(values, condition) returning { output = number, ... }, got a number")
  has(t, "SENS-BAD-RET", "evaluate returning a non-table",
      err_of { parameters = { a = { 0, 1 } }, evaluate = function() return 7 end },
      "evaluate must return a table { output = number, ... }, got a number at a = 0 (sample 1 of 5)")
  has(t, "SENS-BAD-OUT", "an output that is not a number",
      err_of { parameters = { a = { 0, 1 } }, evaluate = function(x) return { y = x.a > 0.6 and "fast" or 1 } end },
      "output 'y' is a string, not a number, at a = 0.75 (sample 4 of 5)")
  has(t, "SENS-BAD-MISSING", "an output that goes missing",
      err_of { parameters = { a = { 0, 1 } }, evaluate = function(x) return { y = 1, z = x.a < 0.5 and 1 or nil } end },
      "evaluate returned no output 'z' at a = 0.5 (sample 3 of 5)")
  has(t, "SENS-BAD-COND", "conditions not a list",
      err_of { parameters = { a = { 0, 1 } }, evaluate = f, conditions = 5 },
      "'conditions' must be a list { c1, c2, ... }, got a number")
  has(t, "SENS-BAD-COND-KEYS", "conditions with named keys",
      err_of { parameters = { a = { 0, 1 } }, evaluate = f, conditions = { hot = 1 } },
      "'conditions' must be a list { c1, c2, ... } (keys 1..0): it has the key 'hot'")
  has(t, "SENS-BAD-MEAN", "an output of mean 0",
      err_of { parameters = { a = { -1, 1 } }, evaluate = function(x) return { y = x.a } end },
      "output 'y', parameter 'a': the output's mean over the 5 samples is 0")
  has(t, "SENS-BAD-KEY", "an unknown option", err_of { parameters = { a = { 0, 1 } }, evaluate = f, sample = 3 },
      "unknown option 'sample' (did you mean 'samples'?)")
  has(t, "SENS-BAD-INF-OUT", "an output that is not finite",
      err_of { parameters = { a = { 0, 1 } }, evaluate = function() return { y = 1 / 0 } end },
      "output 'y' = inf is not a finite number at a = 0 (sample 1 of 5)")
end)

test.procedure("sensitivity: Frischemeier's EHA-SM, settling time to the controller gain", function(t)
  -- P control: the loop is close to first order, t_s ~ 4/K_v with K_v
  -- proportional to kp (the example's comment), so t_s ~ 1/kp.  The index
  -- must be negative, near the index of 1/kp itself over the same range;
  -- the rod's viscous friction (1e3..3e3 N s/m, below the example's 5e3)
  -- hardly changes a 5 mm step: its index is small beside kp's.
  local sm = require "frischemeier_eha_sm"
  local ok = true
  local r = eha.sensitivity {
    parameters = { ["control.kp"] = { 0.5, 2 }, ["cylinder.friction.viscous"] = { "1e3 N*s/m", "3e3 N*s/m" } },
    evaluate = function(x)
      local res, msg = sm.actuator:with(x):step { to = "5 mm", duration = "1 s", dt = "1 ms" }
      if not res then ok = false; error(msg) end
      return { settling_time = res.metrics.settling_time }
    end }
  local ideal = eha.sensitivity { parameters = { kp = { 0.5, 2 } },
                                  evaluate = function(x) return { y = 1 / x.kp } end }.y.kp.mean
  local s = r.settling_time["control.kp"].mean
  t:truth("SENS-SM-RUN", "every step simulated", ok)
  t:max("SENS-SM-KP-SIGN", "index of the settling time to kp (negative)", s, 0)
  t:near("SENS-SM-KP", string.format("index of the settling time to kp, near that of 1/kp (%.4f)", ideal),
         s, ideal, 0.1 * math.abs(ideal))
  t:max("SENS-SM-VISC", "|index| of the settling time to the viscous friction (< 0.01)",
        math.abs(r.settling_time["cylinder.friction.viscous"].mean), 0.01)
end)

test.procedure("sensitivity: on worker processes", function(t)
  local spec = function(w)
    return { parameters = { a = { 0, 1 }, b = { "1 mm", "3 mm" } }, samples = 5, conditions = { 1, 2, 3 }, workers = w,
             evaluate = function(x, c) return { y = math.exp(c * x.a) + x.b * 1e3, z = x.a * x.b + c } end }
  end
  local one, two = eha.sensitivity(spec(1)), eha.sensitivity(spec(2))
  local same = true
  for _, o in ipairs { "y", "z" } do
    for _, p in ipairs { "a", "b" } do
      same = same and one[o][p].mean == two[o][p].mean and one[o][p].std == two[o][p].std
      for c = 1, 3 do same = same and one[o][p].per_condition[c] == two[o][p].per_condition[c] end
    end
  end
  t:truth("SENS-WORKERS", "two workers give the indices of one, bit for bit", same)
  local ok, msg = pcall(eha.sensitivity, { parameters = { a = { 0, 1 } }, samples = 3, workers = 2,
                                          evaluate = function(x) if x.a > 0.6 then error("bad point") end return { y = 1 + x.a } end })
  t:truth("SENS-WORKERS-ERR", "an error of evaluate in a worker reaches the script: " .. tostring(msg),
          not ok and tostring(msg):find("bad point", 1, true) ~= nil)
  local ok2, msg2 = pcall(eha.sensitivity, { parameters = { a = { 0, 1 } }, workers = -1, evaluate = function() return { y = 1 } end })
  t:truth("SENS-WORKERS-BAD", "workers = -1 is refused: " .. tostring(msg2), not ok2 and tostring(msg2):find("workers = -1", 1, true) ~= nil)
end)
