-- Physics a designer can trust (issue 7): loaded starts in equilibrium,
-- stiction that lets go, the cavitation floor, tolerances that scale with
-- rtol, metrics that cannot pass a stuck actuator.  Run by tests/physics.t
-- with the examples beside it.
local eha = require "ehalab"
local test = require "ehalab.test"

local sm = require "frischemeier_eha_sm"
local sp = require "frischemeier_eha_sp"
local yeha = require "yang2024_eha"
local ycva = require "yang2024_cva"

-- the examples with dry friction, and a constant load each holds (about 80 %
-- of the stall load of Frischemeier's 102 kN, 70 % of Yang's 100 kN)
local cases = {
  { name = "frischemeier_eha_sm", act = sm.actuator, load = 80e3 },
  { name = "frischemeier_eha_sp", act = sp.actuator, load = 80e3 },
  { name = "yang2024_eha", act = yeha.actuator, load = 70e3 },
  { name = "yang2024_cva", act = ycva.actuator, load = 70e3 },
}

local function spec_of(act) return act:spec() end

test.procedure("stiction: in stick mode the friction never exceeds the break-away force", function(t)
  for _, c in ipairs(cases) do
    local fs = spec_of(c.act).cylinder.friction.breakaway
    local r, msg = c.act:run { command = 0, load = c.load, duration = "0.5 s" }
    t:truth("PHY-STICK-RUN-" .. c.name, c.name .. ": holds " .. c.load / 1e3 .. " kN", r ~= nil, msg)
    if r then
      local worst = 0
      local v, f = r:series("v"), r:series("F_friction")
      for k = 1, r.n do
        if v[k] == 0 then worst = math.max(worst, math.abs(f[k])) end
      end
      -- stuck samples: exactly zero velocity; 1e-6 is the solver's root tolerance (rod.h)
      t:max("PHY-STICK-" .. c.name, c.name .. ": largest friction while stuck / break-away force",
            worst / fs, 1 + 1e-6)
    end
  end
end)

test.procedure("stiction: a load ramp breaks the rod away at the break-away force", function(t)
  -- Yang's EHA at rest, no load, then 2 kN/s: while the rod sticks the
  -- chambers do not move, so the driving force is the load itself and the rod
  -- must let go when it reaches the break-away force of 377 N, at 0.1885 s
  local k = 2000
  local r = assert(yeha.actuator:run { command = 0, load = function(tt) return k * tt end,
                                       duration = "0.3 s", dt = "0.1 ms" })
  local ts, v = r:series("t"), r:series("v")
  local t_go
  for i = 1, r.n do
    if v[i] ~= 0 then t_go = ts[i]; break end
  end
  t:near("PHY-RAMP-GO", "release time of the rod (s)", t_go, 377 / k, 1.5e-4)
  local fs, worst = 377, 0
  local f = r:series("F_friction")
  for i = 1, r.n do
    if v[i] == 0 then worst = math.max(worst, math.abs(f[i])) end
  end
  t:max("PHY-RAMP-FMAX", "largest friction while stuck (N)", worst, fs * (1 + 1e-6))
end)

test.procedure("equilibrium: a loaded start rests, the low side at the boost pressure", function(t)
  for _, c in ipairs(cases) do
    local s = spec_of(c.act)
    local A, Ab = s.cylinder.area, s.cylinder.area_b or s.cylinder.area
    local r = assert(c.act:run { command = 0, load = c.load, duration = "0.5 s" })
    local pa, pb = r:value("p_A", 0), r:value("p_B", 0)
    -- the pressures carry the load at t = 0
    t:near("PHY-EQ-F-" .. c.name, c.name .. ": pressure force at t = 0 (N)", A * pa - Ab * pb, c.load, 1e-6 * c.load)
    local vmax = 0
    for _, v in ipairs(r:series("v")) do vmax = math.max(vmax, math.abs(v)) end
    -- closed loop: still except for numerical noise (a leakage drift is fed by the pump)
    t:max("PHY-EQ-V-" .. c.name, c.name .. ": largest rod speed while holding (m/s)", vmax, 1e-6)
    t:max("PHY-EQ-X-" .. c.name, c.name .. ": position drift over 0.5 s (m)",
          math.abs(r:final("x") - r:value("x", 0)), 1e-6)
    if c.act.architecture ~= "cva" then
      -- EHA: the low side sits at the reservoir (boost) pressure (a CVA's
      -- chambers sit where the valve's bridge holds them)
      t:near("PHY-EQ-PLOW-" .. c.name, c.name .. ": low side at t = 0 (Pa)", math.min(pa, pb),
             s.reservoir.pressure, 1e3)
    end
  end
  -- Yang velocity step (b), 100 kN open loop: the rod sinks at the speed the
  -- leakage gives from t = 0, with no slam before the step at 0.1 s
  local st = require("yang2024_tests").steps[2]
  local r = assert(yeha.velocity_step(st))
  t:min("PHY-EQ-VSB-PB", "velocity step (b): p_B at t = 0 above the reservoir less 1 kPa (Pa)",
        r:value("p_B", 0), 0.5e6 - 1e3)
  t:near("PHY-EQ-VSB-V", "velocity step (b): rod speed at 0.09 s equals the one at t = 0 (m/s)",
         r:value("v", 0.09), r:value("v", 0), 1e-5)
  -- no equilibrium: more than the relief valve holds
  local ok, msg = pcall(sm.actuator.run, sm.actuator, { command = 0, load = 2e6, duration = "0.1 s" })
  t:truth("PHY-EQ-NONE", "a load above what the relief valves hold is refused with the reason",
          not ok and tostring(msg):find("no equilibrium", 1, true) ~= nil, msg)
end)

test.procedure("cavitation: no pressure falls to the vapour pressure", function(t)
  -- Yang's CVA, valve wide open to extend while a 200 kN load pulls the
  -- same way (an overrunning load twice the rating): the rod runs faster
  -- than the valve can feed meter-in chamber A, which cavitates
  local r = assert(ycva.actuator:run { mode = "open", command = 10, duration = "0.05 s", dt = "0.05 ms",
                                       load = function(tt) return tt > 0.005 and -200e3 or 0 end })
  local floor = -101325 + 1000          -- gauge: the default vapour pressure, 1 kPa absolute
  for _, ch in ipairs { "p_A", "p_B", "p_P", "p_T" } do
    local lo = math.huge
    for _, p in ipairs(r:series(ch)) do lo = math.min(lo, p) end
    t:min("PHY-CAV-" .. ch, "least " .. ch .. " above the vapour pressure (Pa gauge)", lo, floor)
  end
  local cav = r.cavitation
  local where = {}
  for _, c in ipairs(cav) do where[#where + 1] = c.node end
  t:truth("PHY-CAV-MARK", "the result marks where it cavitated (" .. table.concat(where, ", ") .. ")",
          #cav >= 1 and cav[1].node == "A" and cav[1].gas_max > 1e-6)
  t:max("PHY-CAV-BAL", "energy balance residual with cavitation", math.abs(r.balance.relative), 1e-4)
  local stage = {}
  for _, l in ipairs(r.ledger) do stage[l.name] = l.stage end
  t:truth("PHY-CAV-STAGE", "ledger stages: gas and hydraulic in the cylinder, valve_throttling in the lines, load the output",
          stage.gas == "cylinder" and stage.hydraulic == "cylinder" and stage.valve_throttling == "lines and valves"
          and stage.load == "output")
  local g = r.energy.gas
  t:truth("PHY-CAV-LEDGER", "the gas term is in the ledger and non-zero (" .. tostring(g) .. " J)",
          type(g) == "number" and g ~= 0)
end)

test.procedure("cavitation: an EHA without make-up valves floors at the vapour pressure", function(t)
  -- a speed-source motor drives the pump open loop while a load twice what
  -- the pressure side can hold pulls the rod the same way: with no check
  -- valves, side B (the pump's suction) is emptied faster than it is fed
  local act = eha.actuator {
    architecture = "fpvs",
    motor = eha.motor.lag2 { wn = "200 rad/s", zeta = 1, speed_max = "400 rad/s" },
    pump = eha.pump.linear { displacement = "2 cm3/rev", leak_speed = 0.02, leak_pressure = "1e-13 m^3/(Pa*s)" },
    cylinder = eha.cylinder { area = "20 cm2", stroke = "0.2 m", dead_volume = "5e-5 m3", line_volume = "5e-5 m3" },
    load = { mass = "50 kg" },
    reservoir = eha.reservoir { pressure = "0 bar" },
    control = eha.control.p { kp = 1, speed_gain = 1e4 },   -- unused: the run is open loop
  }
  local r = assert(act:run { mode = "open", command = eha.signal.step { from = 0, to = 300, at = 0.01 },
                             load = function(tt) return tt > 0.02 and -40e3 or 0 end, duration = "0.1 s", dt = "0.05 ms" })
  local floor = -101325 + 1000
  for _, ch in ipairs { "p_A", "p_B" } do
    local lo = math.huge
    for _, p in ipairs(r:series(ch)) do lo = math.min(lo, p) end
    t:min("PHY-CAV-EHA-" .. ch, "least " .. ch .. " above the vapour pressure (Pa gauge)", lo, floor)
  end
  local nodes = {}
  for _, c in ipairs(r.cavitation) do nodes[#nodes + 1] = c.node end
  t:truth("PHY-CAV-EHA-MARK", "the result marks the cavitating side (" .. table.concat(nodes, ", ") .. ")", #nodes >= 1)
  t:max("PHY-CAV-EHA-BAL", "energy balance residual with cavitation", math.abs(r.balance.relative), 1e-4)
end)

test.procedure("tolerances: the error falls as rtol falls", function(t)
  local ref = assert(sm.actuator:step { to = "10 mm", duration = "0.3 s", rtol = 1e-11 })
  local err = {}
  for _, tol in ipairs { 1e-4, 1e-6, 1e-8 } do
    local r = assert(sm.actuator:step { to = "10 mm", duration = "0.3 s", rtol = tol })
    local e = 0
    local xs, xr = r:series("x"), ref:series("x")
    for k = 1, r.n do e = math.max(e, math.abs(xs[k] - xr[k])) end
    err[#err + 1] = e
  end
  t:truth("PHY-TOL-FALL", string.format("position error %.3g > %.3g > %.3g m", err[1], err[2], err[3]),
          err[1] > err[2] and err[2] > err[3])
  -- before the tolerances scaled, 10 nm of absolute tolerance on x kept the
  -- error near 1 um whatever rtol was asked for
  t:max("PHY-TOL-TIGHT", "position error at rtol 1e-8 (m)", err[3], 2e-8)
end)

test.procedure("metrics: a stuck or short response cannot pass", function(t)
  -- the rod held by 1e9 N of break-away force
  local stuck = sm.actuator:with { ["cylinder.friction.breakaway"] = 1e9, ["cylinder.friction.coulomb"] = 1e9 }
  local r = assert(stuck:step { to = "10 mm", duration = "0.5 s" })
  local m = r.metrics
  t:truth("PHY-MET-STUCK-RISE", "a stuck rod has no rise time", m.rise_time ~= m.rise_time and m.rose == false)
  t:truth("PHY-MET-STUCK-SETTLED", "a stuck rod is not settled", m.settled == false)
  -- (the P law's rest point is a fraction of a micrometre short of 0)
  t:near("PHY-MET-STUCK-ERR", "its steady-state error is the whole step (m)", m.steady_state_error, 0.01, 1e-5)
  -- a P law that stops short: the 20 kN study's 50 mm step at 1 s
  local study = require "eha_study_20kN"     -- the module is the actuator
  local r2 = assert(study:step { to = "50 mm", duration = "1 s", settling = 0.01 })
  t:truth("PHY-MET-SHORT", string.format("1 s after a 50 mm step, %.2f mm short of a 0.5 mm band: not settled",
          r2.metrics.steady_state_error * 1e3), r2.metrics.settled == false and r2.metrics.steady_state_error > 0.5e-3)
end)

test.procedure("stiction: a sine load just above the break-away force releases the rod at every peak", function(t)
  -- The EHA-SM at rest, its rod stuck, under 1.52 kN at 0.2 Hz: the rod
  -- cannot move, so its pressures stay and the driving force is the load;
  -- near each of the 8 peaks in 20 s it passes the 1.5 kN break-away force
  -- and the rod must slide and stick again.  With no input step limit the
  -- quiescent stuck state let CVODE step across whole periods and the rod
  -- never moved (3 steps, 0 events).
  local r = assert(sm.actuator:run { command = 0, duration = "20 s", dt = "10 ms",
                                     load = eha.signal.sine { amplitude = "1.52 kN", frequency = "0.2 Hz" } })
  local vmax = 0
  for _, v in ipairs(r:series("v")) do vmax = math.max(vmax, math.abs(v)) end
  t:min("PHY-SINE-RELEASE", "largest rod speed under the sine load (m/s)", vmax, 1e-4)
  -- a release and a stick at each of the 8 peaks
  t:min("PHY-SINE-EVENTS", "stick/slip events in 20 s", r.stats.events, 16)
end)
