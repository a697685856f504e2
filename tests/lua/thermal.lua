-- thermal.accumulator (issue 11 item 6, Frischemeier 3.3, eqs 5-7): the
-- three equations against hand calculations, a duty point from a real run
-- (its energy is the ledger's input less output), a window of it, the
-- self-sufficient case and each bad input.  Run by tests/thermal.t beside
-- the examples.
local test = require "ehalab.test"
local thermal = require "ehalab.thermal"

-- the hand calculation (the same as tests/c/test_thermal.c): three points,
--   1: 50 W for 600 s = 30 kJ;  2: 2000 W in, 1200 W out for 60 s = 48 kJ;  3: 25 W for 1000 s = 25 kJ
-- dTheta_min = 90 - 50 = 40 K;  c_f m = 900 J/(kg K) x 1 kg = 900 J/K, so c_f m dTheta = 36 kJ
-- and the bracket 48 - 36 = 12 kJ;  T*_op = the worst point's 60 s
--   eq 7:  A_Acc = 2 x 0.5 x 12000 / (10 x 40 x 60) = 0.5 m^2
--   eq 6:  the required alpha A = 2 x 12000 / (40 x 60) = 10 W/K
-- with the design alpha_EHA A_EHA = 10 W/(m^2 K) x 0.8 m^2 = 8 W/K:
--   eq 6's right-hand side 8 x 40 x 60 / 2 + 36000 = 45600 J
--   the end temperature 50 degC + 48000 / (8 x 60 / 2 + 900) K = 50 + 42.105263 degC
--   t_spread = 2 x 12000 / (8 x 40) = 75 s;  t_reach at 800 W = 36000 / (800 - 160) = 56.25 s
local duty = {
  { input_power = "50 W", time = "10 min", name = "cruise" },
  { input_power = "2 kW", output_power = "1.2 kW", time = "60 s", name = "OP1" },
  { input_power = 25, output_power = 0, time = 1000 },
}
local base = { duty = duty, alpha_acc = "10 W/(m^2*K)", kappa_loss = 0.5, c_f = "0.9 kJ/(kg*K)", mass = "1 kg",
               theta_env_max = "50 degC", theta_fluid_max = "90 degC" }

local function with(changes)
  local s = {}
  for k, v in pairs(base) do s[k] = v end
  for k, v in pairs(changes) do s[k] = v end
  return s
end

test.procedure("thermal: eqs 5-7 against the hand calculation", function(t)
  local th = thermal.accumulator(base)
  t:near("THM-EQ5-E", "eq 5: dE_loss,max = 48 kJ (J)", th.dE_loss_max, 48000, 1e-9)
  t:truth("THM-EQ5-WORST", "eq 5: the worst point is OP1, the second", th.worst == 2, "worst = " .. tostring(th.worst))
  t:near("THM-EQ5-P1", "point 1: 50 W x 600 s (J)", th.per_point[1].dE, 30000, 1e-9)
  t:near("THM-EQ5-P3", "point 3: 25 W x 1000 s (J)", th.per_point[3].dE, 25000, 1e-9)
  t:near("THM-DTHETA", "dTheta_min = 90 - 50 degC (K)", th.dtheta, 40, 1e-12)
  t:near("THM-TOP", "T*_op defaults to the worst point's 60 s", th.t_op, 60, 0)
  t:near("THM-EQ6-CM", "c_f m dTheta_min = 36 kJ (J)", th.heat_capacity, 36000, 1e-9)
  t:near("THM-EQ7-BR", "the bracket dE - c_f m dTheta = 12 kJ (J)", th.bracket, 12000, 1e-9)
  t:truth("THM-NOT-SELF", "the heat capacity does not suffice", th.self_sufficient == false)
  t:near("THM-EQ7", "eq 7: A_Acc = 2 0.5 12000 / (10 40 60) = 0.5 m^2", th.area_acc, 0.5, 1e-14)
  t:near("THM-EQ6-AA", "eq 6 for alpha_EHA A_EHA: 10 W/K", th.alpha_area_required, 10, 1e-12)
  t:truth("THM-NO-DESIGN", "no design given: no end temperature, no t_reach", th.theta_end == nil and th.t_reach == nil)
  -- eq 7 with kappa = 1 and alpha_Acc = 10 is eq 6's required surface 10 W/K / 10 W/(m^2 K)
  local k1 = thermal.accumulator(with { kappa_loss = 1 })
  t:near("THM-EQ7-EQ6", "kappa = 1: A_Acc = eq 6's alpha A / alpha_Acc = 1 m^2", k1.area_acc, k1.alpha_area_required / 10, 1e-14)
  local long = thermal.accumulator(with { t_op = "2 min" })
  t:near("THM-EQ7-TOP", "T*_op = 120 s given: A_Acc = 0.25 m^2", long.area_acc, 0.25, 1e-14)
  local pct = thermal.accumulator(with { kappa_loss = "50 %" })
  t:near("THM-KAPPA-PCT", "kappa_loss as \"50 %\" is 0.5 (A_Acc m^2)", pct.area_acc, 0.5, 1e-14)
  -- a design
  local d = thermal.accumulator(with { alpha_eha = "10 W/(m^2*K)", area_eha = "0.8 m^2" })
  t:near("THM-D-AA", "alpha_EHA A_EHA = 8 W/K", d.alpha_area, 8, 1e-14)
  t:near("THM-D-EQ6", "eq 6's right-hand side for the design: 45600 J", d.energy_capacity, 45600, 1e-9)
  t:near("THM-D-END", "eq 6 for dTheta: the worst cycle ends at 50 + 42.105263 degC (K)", d.theta_end,
         323.15 + 48000 / 1140, 1e-10)
  t:near("THM-D-SPREAD", "eq 6 for T*_op, dE fixed: 75 s", d.t_spread, 75, 1e-12)
  t:near("THM-D-REACH", "eq 6 for T*_op, dE = P T: OP1's 800 W reaches 90 degC at 56.25 s", d.t_reach, 56.25, 1e-12)
  t:truth("THM-D-REACH-PT", "t_reach: OP1 reaches first; 50 W and 25 W are below alpha A dTheta / 2 = 160 W",
          d.reach_point == 2 and d.per_point[1].t_reach == math.huge and d.per_point[3].t_reach == math.huge
          and math.abs(d.power_carried - 160) < 1e-12)
  -- the sheet: a row per point and per value, each citing its equation
  local cites = { ["eq 5"] = 0, ["eq 6"] = 0, ["eq 7"] = 0 }
  for _, row in ipairs(d.sheet) do
    for k in pairs(cites) do if row[4]:find(k, 1, true) then cites[k] = cites[k] + 1 end end
  end
  t:truth("THM-SHEET", string.format("the sheet cites eq 5 (%d rows), 6 (%d), 7 (%d)", cites["eq 5"], cites["eq 6"], cites["eq 7"]),
          cites["eq 5"] >= 4 and cites["eq 6"] >= 4 and cites["eq 7"] >= 2 and #d.sheet[1] == 4)
  t:truth("THM-TEXT", "th:text() prints the sheet", d:text():find("accumulator cooling surface A_Acc", 1, true) ~= nil)
end)

test.procedure("thermal: a duty point from a run's ledger", function(t)
  local sm = require "frischemeier_eha_sm"
  -- a 5 mm step against 20 kN for 1 s: the rod does work, so the output is not 0
  local r = assert(sm.actuator:step { to = "5 mm", duration = "1 s", load = "20 kN" })
  local b = r.balance
  local th = thermal.accumulator(with { duty = { { result = r, name = "step" } } })
  local p = th.per_point[1]
  t:min("THM-RUN-OUT", "the load took energy (J)", b.output, 10)
  t:near("THM-RUN-DE", "dE = the ledger's input less output energy, exactly (J)", p.dE, b.input - b.output, 0)
  local sin, sout = 0, 0
  for _, term in ipairs(r.ledger) do
    if term.kind == "input" then sin = sin + term.energy elseif term.kind == "output" then sout = sout + term.energy end
  end
  t:near("THM-RUN-TERMS", "dE = the sum of the input terms less the output terms (J, rounding)", p.dE, sin - sout,
         1e-12 * sin)
  t:near("THM-RUN-BAL", "dE = losses + stored within the balance residual (J)", p.dE, b.loss + b.stored,
         math.abs(b.residual) + 1e-12 * b.input)
  t:near("THM-RUN-T", "the point's time is the run's 1 s", p.time, 1, 1e-12)
  t:near("THM-RUN-WORST", "the only point is eq 5's maximum (J)", th.dE_loss_max, p.dE, 0)
  t:truth("THM-RUN-SELF", "55 J cannot heat 1 kg by 40 K: self-sufficient, no surface",
          th.self_sufficient and th.area_acc == 0 and th.alpha_area_required == 0)
  -- windows: the whole run from the running integrals E_<term>, and three windows that add up
  local function window(a, z) return thermal.accumulator(with { duty = { { result = r, from = a, to = z } } }).per_point[1] end
  local all = window(0, "1 s")
  t:near("THM-WIN-ALL", "the window [0, 1 s] gives the ledger's energy (J, E_ channels)", all.dE, p.dE, 1e-9 * b.input)
  local w1, w2, w3 = window(0, "0.2 s"), window("0.2 s", "0.6 s"), window("0.6 s", "1 s")
  t:near("THM-WIN-SUM", "windows [0, 0.2], [0.2, 0.6], [0.6, 1] s add up to the run (J)", w1.dE + w2.dE + w3.dE, p.dE,
         1e-9 * b.input)
  t:near("THM-WIN-T", "a window's time is to - from", w2.time, 0.4, 1e-12)
  t:truth("THM-WIN-DEFAULT", "from alone runs to the run's end",
          math.abs(thermal.accumulator(with { duty = { { result = r, from = "0.6 s" } } }).per_point[1].dE - w3.dE) < 1e-12 * b.input)
  -- the run beside a hand point: eq 5 takes the larger
  local both = thermal.accumulator(with { duty = { { result = r }, duty[2] } })
  t:truth("THM-RUN-MAX", "beside OP1's 48 kJ the step is not the worst", both.worst == 2 and both.dE_loss_max == 48000)
end)

test.procedure("thermal: the heat capacity suffices", function(t)
  -- 2 kg store 900 x 2 x 40 = 72 kJ > 48 kJ: bracket -24 kJ
  local th = thermal.accumulator(with { mass = "2 kg", alpha_eha = "10 W/(m^2*K)", area_eha = "0.8 m^2" })
  t:truth("THM-SELF", "self_sufficient", th.self_sufficient == true)
  t:near("THM-SELF-BR", "the bracket 48 - 72 kJ (J)", th.bracket, -24000, 1e-9)
  t:near("THM-SELF-A", "no cooling surface (m^2)", th.area_acc, 0, 0)
  t:near("THM-SELF-AA", "no alpha A needed (W/K)", th.alpha_area_required, 0, 0)
  t:near("THM-SELF-END", "the worst cycle ends at 50 degC + 48000 / (240 + 1800) K (K)", th.theta_end,
         323.15 + 48000 / 2040, 1e-10)
  -- exactly the heat capacity: bracket 0 counts as sufficient
  local edge = thermal.accumulator(with { duty = { { input_power = "600 W", time = "60 s" } } })
  t:truth("THM-SELF-EDGE", "dE = c_f m dTheta = 36 kJ exactly: self-sufficient", edge.self_sufficient and edge.area_acc == 0)
end)

-- the message of a rating that must fail
local function refused(spec)
  local ok, msg = pcall(function() local th = thermal.accumulator(spec); return th end)   -- not a tail call: this file's line
  return not ok and tostring(msg) or "(accepted)"
end

test.procedure("thermal: bad input", function(t)
  local sm = require "frischemeier_eha_sm"
  local r = assert(sm.actuator:step { to = "2 mm", duration = "0.2 s" })
  local cases = {
    { "THM-BAD-THETA", "theta_fluid_max = theta_env_max",
      "theta_fluid_max = 323.15 K (50.00 degC) must be above theta_env_max = 323.15 K", with { theta_fluid_max = "50 degC" } },
    { "THM-BAD-THETA2", "theta_fluid_max below theta_env_max", "(accepted: theta_fluid_max > theta_env_max",
      with { theta_fluid_max = "40 degC" } },
    { "THM-BAD-BARE", "a temperature in degC without its unit", "theta_env_max = 50 is a bare number, read as 50 K",
      with { theta_env_max = 50 } },
    { "THM-BAD-KAPPA0", "kappa_loss = 0", "kappa_loss = 0 is out of range (accepted: (0, 1]", with { kappa_loss = 0 } },
    { "THM-BAD-KAPPA", "kappa_loss above 1", "kappa_loss = 1.5 is out of range (accepted: (0, 1]", with { kappa_loss = 1.5 } },
    { "THM-BAD-ALPHA", "alpha_acc = 0", "alpha_acc = 0 W/(m^2 K) is out of range (accepted: > 0", with { alpha_acc = 0 } },
    { "THM-BAD-ALPHA-NEG", "a negative alpha_eha", "alpha_eha = -3 W/(m^2 K) is out of range (accepted: > 0",
      with { alpha_eha = -3, area_eha = 1 } },
    { "THM-BAD-PAIR", "alpha_eha without area_eha", "area_eha is missing", with { alpha_eha = 10 } },
    { "THM-BAD-EMPTY", "an empty duty list", "the duty list is empty", with { duty = {} } },
    { "THM-BAD-EFF", "an output above the input", "duty[1]: output_power = 3000 W exceeds input_power = 2000 W",
      with { duty = { { input_power = "2 kW", output_power = "3 kW", time = 1 } } } },
    { "THM-BAD-TIME", "a zero operating time", "duty[1].time = 0 s is out of range (accepted: > 0)",
      with { duty = { { input_power = "2 kW", time = 0 } } } },
    { "THM-BAD-WIN", "a window outside the run", "duty[1]: the window from 0.1 s to 0.5 s is out of range",
      with { duty = { { result = r, from = "0.1 s", to = "0.5 s" } } } },
    { "THM-BAD-RESULT", "a result that is not a run", "duty[1].result must be a run's result",
      with { duty = { { result = { balance = {} } } } } },
    { "THM-BAD-UNIT", "alpha in the wrong dimension", "thermal: alpha_acc: '10 W/K'", with { alpha_acc = "10 W/K" } },
    { "THM-BAD-KEY", "an unknown field", "unknown field 'kapa_loss'", with { kapa_loss = 0.5 } },
    { "THM-BAD-MISSING", "a missing mass", "thermal: mass is required", with { mass = false } },
  }
  for _, c in ipairs(cases) do
    local spec = c[4]
    if spec.mass == false then spec.mass = nil end
    local msg = refused(spec)
    t:truth(c[1], c[2] .. " is refused: " .. msg,
            msg:find(c[3], 1, true) ~= nil and msg:find("^[^\n]*thermal%.lua:%d+: thermal") ~= nil
            and not msg:find("ehalab/thermal", 1, true),
            "expected '" .. c[3] .. "' at this file's line")
  end
end)
