-- The gas-charged boost accumulator in an EHA circuit (issue 8, item 5):
-- Yang 2024's EHA with its reservoir replaced by an accumulator.  Reference
-- values are closed forms written out here from the polytropic gas law
-- (man ehalab-lua(7), eha.accumulator), not read back from the program.
-- Run by tests/accumulator.t with the examples beside it.
local eha = require "ehalab"
local test = require "ehalab.test"
local y = require "yang2024_eha"

local s = y.actuator:spec()
local pr, pa = s.reservoir.pressure, s.fluid.ambient_pressure

-- Yang's EHA with the accumulator acc instead of the reservoir; over: more fields
local function with_acc(acc, over)
  local spec = {}
  for k, v in pairs(s) do spec[k] = v end
  spec.reservoir = nil
  spec.accumulator = acc
  for k, v in pairs(over or {}) do spec[k] = v end
  return eha.actuator(spec)
end

-- the closed forms: liquid stored at p, pressure at V, energy G from empty
local function gas(p0, V0, n)
  local P0 = p0 + pa
  local g = {}
  function g.volume(p) return V0 * (1 - (P0 / (p + pa))^(1 / n)) end
  function g.pressure(v) return P0 * (V0 / (V0 - v))^n - pa end
  function g.G(v) local vg = V0 - v; return (P0 * (V0 / vg)^n * vg - P0 * V0) / (n - 1) - pa * v end
  function g.compliance(p) local P = p + pa; return V0 * (P0 / P)^(1 / n) / (n * P) end
  return g
end

local p0, V0, n = 0.8 * pr, 0.5e-3, 1.4
local g = gas(p0, V0, n)
local act = with_acc(eha.accumulator { precharge_pressure = p0, gas_volume = "0.5 L", pressure = pr })

test.procedure("accumulator: the gas law, its start and its stored energy in a 15 mm step", function(t)
  local r = assert(act:step { to = "15 mm", duration = "1 s" })
  t:near("ACC-START", "liquid stored at the start (m^3)", r:value("V_accumulator", 0), g.volume(pr), 1e-12 * g.volume(pr))
  local worst = 0
  local p, v = r:series("p_accumulator"), r:series("V_accumulator")
  for k = 1, r.n do worst = math.max(worst, math.abs(p[k] - g.pressure(v[k])) / p[k]) end
  t:max("ACC-GAS", "largest departure of p_accumulator from the gas law of V_accumulator (relative)", worst, 1e-12)
  local e
  for _, l in ipairs(r.ledger) do if l.name == "accumulator_gas" then e = l.energy end end
  local want = g.G(r:final("V_accumulator")) - g.G(r:value("V_accumulator", 0))
  t:near("ACC-ENERGY", "stored energy of the gas over the step (J)", e, want, 1e-9 * math.abs(want))
  -- the ledger closes: 2e-6 measured at rtol 1e-6 (the quadratures of the
  -- make-up valves' flow spikes against the exact stored energy)
  t:max("ACC-BALANCE", "energy balance residual / input energy", math.abs(r.balance.relative), 1e-5)
  t:truth("ACC-NO-RESERVOIR", "no reservoir input term in the ledger", (function()
    for _, l in ipairs(r.ledger) do if l.name == "reservoir" then return false end end
    return true end)())
end)

test.procedure("accumulator: a large one behaves as the reservoir, its pressure moving by its compliance", function(t)
  local big = with_acc(eha.accumulator { precharge_pressure = p0, gas_volume = "500 L", pressure = pr })
  local gb = gas(p0, 0.5, n)
  local r = assert(big:step { to = "15 mm", duration = "1 s" })
  local r0 = assert(y.actuator:step { to = "15 mm", duration = "1 s" })
  local worst = 0
  for _, tt in ipairs { 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0 } do
    worst = math.max(worst, math.abs(r:value("x", tt) - r0:value("x", tt)))
  end
  -- the boost pressure moves by 0.03 Pa: the two runs differ by the solver's tolerance only
  -- (the solver's tolerance on x is rtol x = 1.5e-8 m: a few of those)
  t:max("ACC-BIG-X", "largest position difference to the reservoir's run (m)", worst, 1e-7)
  local dv = r:final("V_accumulator") - r:value("V_accumulator", 0)
  t:near("ACC-BIG-P", "pressure change = liquid taken in / compliance (Pa)", r:final("p_accumulator") - pr,
         dv / gb.compliance(pr), 1e-3 * math.abs(dv / gb.compliance(pr)))
end)

test.procedure("accumulator: at rest it feeds the cylinder's external leakage, and says when it runs dry", function(t)
  local k_e = 1e-13                  -- m^3/(s Pa): about 0.1 cm^3/s at the boost pressure
  local cyl = {}
  for k, v in pairs(s.cylinder) do cyl[k] = v end
  cyl.external_leakage = k_e
  local leaky = with_acc(eha.accumulator { precharge_pressure = p0, gas_volume = "5 L", pressure = pr },
                         { cylinder = eha.cylinder(cyl) })
  local r = assert(leaky:run { command = 0, duration = "2 s", dt = "1 ms", })
  -- liquid balance at rest: what the accumulator gave is what leaked out,
  -- k_e (p_A + p_B) integrated (trapezoid), between 0.5 s and 2 s where the
  -- flows are smooth.  Beside it, the chambers' liquid expands as their
  -- pressure follows the accumulator's down: V_c (1/beta + gas) n P / V_g of
  -- the leak, about 1e-4 with 5 L (9e-4 measured with 0.5 L)
  local ts, pA, pB = r:series("t"), r:series("p_A"), r:series("p_B")
  local leak, k0 = 0, nil
  for k = 2, r.n do
    if ts[k - 1] >= 0.5 - 1e-12 then
      k0 = k0 or k - 1
      leak = leak + 0.5 * k_e * (pA[k - 1] + pB[k - 1] + pA[k] + pB[k]) * (ts[k] - ts[k - 1])
    end
  end
  local given = r:value("V_accumulator", ts[k0]) - r:final("V_accumulator")
  t:near("ACC-LEAK", "liquid the accumulator gave from 0.5 s to 2 s (m^3)", given, leak, 1e-3 * leak)

  local small = with_acc(eha.accumulator { precharge_pressure = p0, gas_volume = "5 cm3", pressure = 0.85 * pr },
                         { cylinder = eha.cylinder(cyl) })
  local gs = gas(p0, 5e-6, n)
  local none, msg, part = small:run { command = 0, duration = "20 s" }
  t:truth("ACC-DRY", "a run that drains the accumulator stops and says why", none == nil and msg ~= nil and
          msg:find("ran dry", 1, true) ~= nil, msg)
  t:truth("ACC-DRY-PART", "its partial result is kept", part ~= nil and part.n > 100)
  if part then
    t:max("ACC-DRY-V", "liquid left at the last sample / at the start", part:final("V_accumulator") / gs.volume(0.85 * pr), 1e-3)
  end
end)

test.procedure("accumulator: one boost source, named when missing", function(t)
  local spec = {}
  for k, v in pairs(s) do spec[k] = v end
  spec.accumulator = eha.accumulator { precharge_pressure = p0, gas_volume = "1 L", pressure = pr }
  local ok, msg = pcall(eha.actuator, spec)
  t:truth("ACC-BOTH", "a reservoir and an accumulator are refused", not ok and msg:find("not both", 1, true) ~= nil, msg)
  spec.accumulator, spec.reservoir = nil, nil
  ok, msg = pcall(eha.actuator, spec)
  t:truth("ACC-NONE", "no boost source is refused, naming both", not ok and msg:find("reservoir", 1, true) ~= nil and
          msg:find("accumulator", 1, true) ~= nil, msg)
  ok, msg = pcall(eha.accumulator, { precharge_pressure = "1 MPa", gas_volume = "1 L", pressure = "0.5 MPa" })
  t:truth("ACC-RANGE", "a filling pressure below the precharge is refused", not ok and
          msg:find("pressure", 1, true) ~= nil and msg:find("precharge", 1, true) ~= nil, msg)
end)
