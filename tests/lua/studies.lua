-- The third paper's evaluations as library calls (issue 10 items 1-4):
-- act:load_spectrum, act:velocity_step, act:holding and eha.mission on a
-- linear actuator, against closed forms that do not come from the time
-- simulation -- the actuator's linear model (act:linearize, a complex
-- solve) and the leakage laws -- and on Yang's two prototypes.  Run by
-- tests/studies.t with the examples beside it.
local eha = require "ehalab"
local test = require "ehalab.test"

local PI = math.pi

-- A linear EHA: a speed source with a critically damped lag, a pump whose
-- leakage is proportional to the pressure (no speed share, no friction), a
-- cylinder with internal leakage and viscous friction only, a sealed
-- circuit (no make-up valves: the circuit's mean pressure stays at the
-- boost's 10 MPa, so no valve ever opens) and a P position loop:
-- K_v = speed_gain D / A = 50 1/s.
local A = 20e-4                     -- m^2
local D = 2e-6 / (2 * PI)           -- m^3/rad (2 cm3/rev)
local C_l, C_ip = 1e-13, 5e-14      -- m^3/(s Pa): pump, cylinder
local B = 5000                      -- N s/m
local K_V = 50                      -- 1/s
local WN = 50                       -- rad/s: the speed lag (zeta = 1)
local lin_act = eha.actuator {
  architecture = "fpvs",
  fluid = eha.fluid { bulk_modulus = "1.5e9 Pa", gas_fraction = 1e-9 },   -- next to no free gas: a constant stiffness
  motor = eha.motor.lag2 { wn = WN, zeta = 1, speed_max = "2000 rad/s" },
  pump = eha.pump.linear { displacement = D, leak_speed = 0, leak_pressure = C_l },
  cylinder = eha.cylinder { area = A, stroke = "0.2 m", dead_volume = "5e-5 m3", line_volume = "5e-5 m3",
                            leakage = C_ip,
                            friction = eha.friction.coulomb { coulomb = 0, breakaway = 0, viscous = B } },
  load = { mass = "50 kg" },
  reservoir = eha.reservoir { pressure = "10 MPa" },
  control = eha.control.p { kp = 1, speed_gain = K_V * A / D },
}

-- X = G(jw) as a complex pair from a linear Bode at one frequency
local function response(lin, f, input, output)
  local b = lin:bode({ f }, { input = input, output = output })
  local g, ph = b.gain[1], b.phase[1] * PI / 180
  return g * math.cos(ph), g * math.sin(ph)
end

test.procedure("load spectrum of a linear actuator against its linear model", function(t)
  local x0, f, F0 = 5e-3, 1.0, 5e3
  local w = 2 * PI * f
  local s = lin_act:load_spectrum { amplitude = x0, frequency = f, load = F0, settle = 2, periods = 2 }
  t:truth("ST-LS-RUN", "the load spectrum ran", s.error == nil, s.error)
  if s.error then return end
  -- the linear model about mid-stroke (the stroke is +-100 mm) at rest; the load is F0 sin(w t + 90 deg)
  local lin = lin_act:linearize { at = 0, load = 0, outputs = { "x", "dp" } }
  local cr, ci = response(lin, f, "command", "x")
  local fr, fi = response(lin, f, "load", "x")
  -- X1 = Gc x0 + GF F0 e^{j pi/2}
  local xr, xi = cr * x0 - fi * F0, ci * x0 + fr * F0
  local X = math.sqrt(xr * xr + xi * xi)
  local phx = math.atan(xi, xr)
  t:near("ST-LS-X", "fundamental of x against the linear model (m)", s.tracking.x_amplitude, X, 2e-4 * X)
  t:near("ST-LS-AMP", "amplitude error against the linear model (m)", s.tracking.amplitude_error, X - x0, 2e-4 * X)
  t:near("ST-LS-PHASE", "phase error against the linear model (rad)", s.tracking.phase_error, phx, 5e-4)
  -- the mean powers of a sinusoidal steady state: V1 = j w X1
  local P_fric = B * (w * X) ^ 2 / 2
  t:near("ST-LS-FRIC", "viscous friction loss B w^2 |X1|^2 / 2 (W)", s.losses.friction, P_fric, 2e-3 * P_fric)
  local P_out = 0.5 * F0 * w * X * math.cos(phx + PI / 2 - PI / 2)
  t:near("ST-LS-OUT", "output F0 |V1| cos(arg V1 - 90 deg) / 2 (W)", s.output, P_out, 2e-3 * P_out)
  -- the leakage losses C dp^2 from the linear model's pressure difference
  local dr, di = response(lin, f, "command", "dp")
  local gr, gi = response(lin, f, "load", "dp")
  local pr_, pi_ = dr * x0 - gi * F0, di * x0 + gr * F0
  local DP2 = pr_ * pr_ + pi_ * pi_
  t:near("ST-LS-PLEAK", "pump leakage loss C_l |DP1|^2 / 2 (W)", s.losses.pump_leakage, C_l * DP2 / 2, 2e-3 * C_l * DP2 / 2)
  t:near("ST-LS-CLEAK", "cylinder leakage loss C_ip |DP1|^2 / 2 (W)", s.losses.cylinder_leakage, C_ip * DP2 / 2,
         2e-3 * C_ip * DP2 / 2)
  -- what the table adds up to
  t:near("ST-LS-SUM", "input = output + losses + stored (W)", s.input, s.output + s.loss + s.stored, 1e-3 * s.input)
  local st = 0
  for _, v in pairs(s.stages) do st = st + v end
  t:near("ST-LS-STAGES", "the stages' losses add up to the loss (W)", st, s.loss, 1e-9 * s.loss)
  t:near("ST-LS-EFF", "efficiency = output / input", s.efficiency, s.output / s.input, 1e-12)
  t:near("ST-LS-WINDOW", "the window is the two periods after two", s.window.to - s.window.from, 2 / f, 1e-12)
  t:near("ST-LS-FUND", "output = the fundamental's work (the load is a pure sine)", s.output, s.output_fundamental,
         1e-6 * s.output)
  -- a source ahead of the input
  local s2 = lin_act:load_spectrum { amplitude = x0, frequency = f, load = F0, settle = 2, source = { generation = 0.9, distribution = 0.95 } }
  t:near("ST-LS-SRC", "source: input / (0.9 x 0.95)", s2.source.input, s2.input / 0.855, 1e-9 * s2.input)
  t:near("ST-LS-SRC-EFF", "efficiency with the source", s2.efficiency_with_source, s2.efficiency * 0.855, 1e-12)
end)

test.procedure("load spectra: a list of conditions on threads equals one at a time", function(t)
  local conds = { { id = "slow", amplitude = "5 mm", frequency = "0.5 Hz", load = "2 kN" },
                  { id = "fast", amplitude = "2 mm", frequency = "2 Hz", load = { amplitude = "3 kN", phase = "45 deg" } } }
  local many = lin_act:load_spectrum { conditions = conds, workers = 2 }
  t:truth("ST-LIST-N", "two conditions, two results", many.n == 2 and #many == 2)
  for i, c in ipairs(conds) do
    local one = lin_act:load_spectrum { amplitude = c.amplitude, frequency = c.frequency, load = c.load, workers = 1 }
    t:truth("ST-LIST-ID-" .. i, "condition " .. i .. " keeps its id", many[i].id == c.id)
    t:truth("ST-LIST-SAME-" .. i, "condition " .. c.id .. ": the same input and tracking bit for bit",
            many[i].input == one.input and many[i].tracking.phase_error == one.tracking.phase_error)
  end
  t:near("ST-LIST-PHASE", "a load phase of 45 deg is kept in rad", many[2].load_phase, PI / 4, 1e-15)
end)

test.procedure("velocity step of a linear actuator against the closed forms", function(t)
  local F, v1 = 4e3, 20e-3
  local s = lin_act:velocity_step { from = 0, to = v1, load = F, duration = "0.6 s" }
  t:truth("ST-VS-RUN", "the velocity step ran", s.error == nil, s.error)
  if s.error then return end
  -- the ideal command: D w = A v
  t:near("ST-VS-CMD", "the ideal command A v / D (rad/s)", s.command.to, A * v1 / D, 1e-12 * A * v1 / D)
  t:near("ST-VS-CMD0", "the ideal command for 0 m/s", s.command.from, 0, 1e-15)
  -- the leakage (C_l + C_ip) dp slows the rod, dp = (F + B v) / A carrying the
  -- load and the friction: v = (D w / A - C F / A^2) / (1 + C B / A^2); at w = 0 it creeps back
  local C, w1 = C_l + C_ip, A * v1 / D
  local v_end = (D * w1 / A - C * F / A ^ 2) / (1 + C * B / A ^ 2)
  local v_back = -(C * F / A ^ 2) / (1 + C * B / A ^ 2)
  t:near("ST-VS-TERM", "terminal velocity (D w / A - C F / A^2) / (1 + C B / A^2) (m/s)", s.terminal, v_end, 1e-5 * v1)
  t:near("ST-VS-START", "velocity before the step -(C F / A^2) / (1 + C B / A^2) (m/s)", s.v_start, v_back, 1e-5 * v1)
  -- the speed source's critically damped lag dominates: 10-90 % of 1 - (1 + wn t) e^(-wn t) is 3.3579 / wn
  t:near("ST-VS-RISE", "response time 3.3579 / wn of the critically damped speed lag (s)", s.response_time, 3.3579 / WN,
         0.03 * 3.3579 / WN)
  -- the power drawn at the end: the shaft's T w with T = D dp
  local P = D * (F + B * v_end) / A * w1
  t:near("ST-VS-POWER", "power at the end D dp w (W)", s.power_end, P, 1e-4 * P)
  t:truth("ST-VS-DEF", "the definition is stated (" .. s.definition .. ")", s.definition:find("10 %% to 90 %%") ~= nil)
  local s2 = lin_act:velocity_step { from = 0, to = v1, load = F, duration = "0.6 s", levels = { 0.05, 0.95 } }
  t:truth("ST-VS-LEVELS", "5-95 % takes longer than 10-90 %", s2.response_time > s.response_time)
  local s3 = lin_act:velocity_step { from = 0, to = v1, load = F, duration = "0.6 s",
                                     command = function(v) return 2 * A * v / D end }
  t:near("ST-VS-FN", "a command function is used as given", s3.command.to, 2 * A * v1 / D, 1e-9)
end)

test.procedure("holding of a linear actuator: simulation, equilibrium, leakage law", function(t)
  local forces = { 0, 5e3, 10e3, -10e3 }
  local h = lin_act:holding { forces = forces, hold = "2 s" }
  for i, F in ipairs(forces) do
    local x = h[i]
    local tag = string.format("%g kN", F / 1e3)
    t:truth("ST-HOLD-RUN-" .. i, "holding " .. tag .. " ran", x.error == nil and x.equilibrium ~= nil, x.error or x.equilibrium_error)
    if x.error or not x.equilibrium then return end
    local dp = F / A
    local expect = (C_l + C_ip) * dp * dp
    t:near("ST-HOLD-EQ-" .. i, "equilibrium loss (C_l + C_ip) (F/A)^2, " .. tag .. " (W)", x.equilibrium.loss, expect,
           1e-6 * expect + 1e-9)
    t:near("ST-HOLD-YANG-" .. i, "Yang's terms: the pump's C_l (F/A)^2, " .. tag .. " (W)", x.yang.loss, C_l * dp * dp,
           1e-6 * C_l * dp * dp + 1e-9)
    t:near("ST-HOLD-SIM-" .. i, "simulated loss against the equilibrium, " .. tag .. " (W)", x.loss, expect,
           5e-3 * expect + 1e-6)
  end
end)

test.procedure("mission: the share-weighted means of its segments", function(t)
  local levels = { load = { low = "1 kN", high = "4 kN" },
                   speed = { slow = { amplitude = "2 mm", frequency = "0.5 Hz" }, quick = { amplitude = "4 mm", frequency = "1 Hz" },
                             hold = "hold" } }
  local segs = { { id = "S1", share = 0.5, load = "low", speed = "slow" }, { id = "S2", share = "20 %", load = "high", speed = "quick" },
                 { id = "S3", share = 0.2, load = "high", speed = "hold" }, { id = "S4", share = 0.1, load = "low", speed = "slow" } }
  local m = eha.mission(lin_act, { segments = segs, levels = levels, source = 0.9 })
  t:truth("ST-MIS-RUN", "the mission ran", m.error == nil, m.error)
  local a = lin_act:load_spectrum { amplitude = "2 mm", frequency = "0.5 Hz", load = "1 kN" }
  local b = lin_act:load_spectrum { amplitude = "4 mm", frequency = "1 Hz", load = "4 kN" }
  local c = lin_act:holding { force = "4 kN" }
  local input = 0.6 * a.input + 0.2 * b.input + 0.2 * c.input
  local output = 0.6 * a.output + 0.2 * b.output + 0.2 * c.output
  t:near("ST-MIS-IN", "mission input = sum share x segment input (W)", m.input, input, 1e-12 * input)
  t:near("ST-MIS-EFF", "mission efficiency = the energy ratio", m.efficiency, output / input, 1e-12)
  t:near("ST-MIS-SRC", "with the source: efficiency x 0.9", m.efficiency_with_source, 0.9 * output / input, 1e-12)
  local sum = 0
  for _, v in pairs(m.shares) do sum = sum + v end
  t:near("ST-MIS-SHARES", "the loss shares add up to 1", sum, 1, 1e-12)
  t:truth("ST-MIS-HOLD", "the hold segment is a holding run", m.segments[3].holding and m.segments[3].output == c.output)
end)

-- the linear actuator on a loading rig (eha.rig): the rig's force loop
-- against its own physics
local function on_rig(kp, kf)
  local spec = lin_act:spec()
  spec.rig = eha.rig { area = "20 cm2", volume = "0.5 L", supply_pressure = "21 MPa", rated_flow = "20 L/min",
                       time_constant = "3 ms", kp = kp .. " V/kN", ki = "5 V/(kN*s)", kf = kf .. " V*s/mm" }
  return eha.actuator(spec)
end

test.procedure("loading rig: force loop, feedforward, holding", function(t)
  local c = { amplitude = "5 mm", frequency = "1 Hz", load = "5 kN", settle = 2 }
  local ideal = lin_act:load_spectrum(c)
  -- kf = A_L u_max / q_rated = 20 cm2 x 10 V / 20 L/min = 0.06 V per mm/s: the flow the chambers need to follow the rod
  local err = {}
  for _, g in ipairs { { 10, 0 }, { 10, 0.06 }, { 50, 0 }, { 50, 0.06 } } do
    local s = on_rig(g[1], g[2]):load_spectrum(c)
    t:truth("ST-RIG-RUN-" .. g[1] .. "-" .. g[2], "load spectrum on the rig ran", s.error == nil, s.error)
    if s.error then return end
    local r = s.result
    err[g[1] .. "/" .. g[2]] = math.max(r:max("F_rig_error", 2, 4), -r:min("F_rig_error", 2, 4))
    t:max("ST-RIG-BAL-" .. g[1] .. "-" .. g[2], "energy balance with the rig's states in the ODE", math.abs(s.balance_relative), 1e-6)
    if g[1] == 50 and g[2] == 0.06 then
      t:near("ST-RIG-OUT", "the stiff rig's output against the prescribed force's (W)", s.output, ideal.output, 0.01 * ideal.output)
    end
  end
  t:truth("ST-RIG-FF", string.format("the flow feedforward lowers the force error: %.0f -> %.0f N (kp 10), %.0f -> %.0f N (kp 50)",
          err["10/0"], err["10/0.06"], err["50/0"], err["50/0.06"]), err["10/0.06"] < err["10/0"] and err["50/0.06"] < err["50/0"])
  t:max("ST-RIG-KP", "five times the gain: the force error ratio", err["50/0.06"] / err["10/0.06"], 0.3)
  -- at rest the integral removes the force error
  local h = on_rig(10, 0.06):holding { forces = { "5 kN", "-8 kN" }, hold = "2 s" }
  for i, F in ipairs { 5e3, -8e3 } do
    local x = h[i]
    t:near("ST-RIG-HOLD-" .. i, "the rig holds its force command at rest (N)", x.result:mean("F_external", 2, 2.5), F, 1e-3 * math.abs(F))
    t:near("ST-RIG-HOLD-LOSS-" .. i, "holding on the rig: the loss of the leakage law (W)", x.loss, (C_l + C_ip) * (F / A) ^ 2,
           5e-3 * (C_l + C_ip) * (F / A) ^ 2)
  end
  local ok, msg = pcall(eha.rig, { area = 1e-3, volume = 1e-3, supply_pressure = "1 MPa", tank_pressure = "2 MPa",
                                   rated_flow = 1e-4, time_constant = 1e-3, kp = 1e-3 })
  t:truth("ST-RIG-BAD", "a supply below the tank is refused: " .. tostring(msg), not ok and tostring(msg):find("supply_pressure", 1, true) ~= nil)
end)

test.procedure("studies: each writes its report", function(t)
  local report = require "ehalab.report"
  local rep = report.new { name = "studies", title = "The linear actuator's studies" }
  local ls = lin_act:load_spectrum { conditions = { { id = "slow", amplitude = "5 mm", frequency = "0.5 Hz", load = "2 kN" },
                                                   { id = "fast", amplitude = "2 mm", frequency = "2 Hz", load = "1 kN" } } }
  local vs = lin_act:velocity_step { steps = { { id = "up", from = 0, to = "20 mm/s", load = "4 kN" } }, duration = "0.4 s" }
  local h = lin_act:holding { forces = { 0, "5 kN", "10 kN" } }
  local m = eha.mission(lin_act, { segments = { { id = "S1", share = 0.5, load = "low", speed = "slow" },
                                               { id = "S2", share = 0.5, load = "low", speed = "hold" } },
                                  levels = { load = { low = "2 kN" }, speed = { slow = { amplitude = "2 mm", frequency = "0.5 Hz" }, hold = "hold" } } })
  local s = eha.sensitivity { parameters = { ["cylinder.leakage"] = { 1e-14, 1e-13 } }, samples = 3,
                              evaluate = function(x) return { loss = lin_act:with(x):holding { force = "5 kN", simulate = false }.equilibrium.loss } end }
  rep:load_spectra(ls):velocity_steps(vs):holding(h):mission(m):sensitivity(s)
  local md, failures = rep:write()
  t:truth("ST-REP-WRITE", "the report is written (" .. tostring(md) .. ")", md ~= nil and #failures == 0,
          failures and failures[1] and failures[1].reason)
  local csv = eha.read_csv("studies-holding.csv")
  local col = csv["loss (simulated) (W)"]
  t:truth("ST-REP-CSV", "the holding CSV gives back the simulated losses exactly", col ~= nil and col[3] == h[3].loss)
  -- the other files' lines are checked by tests/studies.t (eha.read_csv reads numeric columns only)
end)

test.procedure("a lumped oil temperature: the ledger's losses heat it, the viscosity follows", function(t)
  local spec = lin_act:spec()
  local C, G = 2000, 2
  spec.thermal = eha.thermal.lumped { heat_capacity = C, conductance = G, temperature = "40 degC" }
  local h = eha.actuator(spec):holding { force = "10 kN", hold = "20 s", window = "1 s" }
  local r = h.result
  -- the thermal mass's own balance over the run: C (T_end - T_0) = integral of the losses - G integral (T - T_amb)
  local loss_E = 0
  for _, l in ipairs(r.ledger) do if l.kind == "loss" then loss_E = loss_E + r.energy[l.name] end end
  local ts, Ts = r:series("t"), r:series("T_oil")
  local cool = 0
  for k = 2, r.n do cool = cool + 0.5 * (ts[k] - ts[k - 1]) * ((Ts[k] - 313.15) + (Ts[k - 1] - 313.15)) end
  local lhs = C * (r:final("T_oil") - 313.15)
  t:near("ST-TH-BAL", "C dT = the ledger's loss energy - G integral (T - T_amb) (J)", lhs, loss_E - G * cool, 1e-4 * loss_E)
  -- after the load's ramp the loss is the leakage law's constant P: T_end - T_0 = P/G (1 - e^(-t/tau)) from there on
  local P = (C_l + C_ip) * (10e3 / A) ^ 2
  local t1 = 0.5
  local T1 = r:value("T_oil", t1) - 313.15
  local tau, dt = C / G, r:final("t") - t1
  local expect = P / G + (T1 - P / G) * math.exp(-dt / tau)
  t:near("ST-TH-EXP", "T after the ramp: P/G + (T1 - P/G) e^(-t/tau) (K above the start)", r:final("T_oil") - 313.15, expect,
         1e-4 * expect)
  -- a gear pump: its leakage grows as the oil heats and thins (Yang's EHA, holding 50 kN)
  local yeha = require "yang2024_eha"
  local ys = yeha.actuator:spec()
  ys.thermal = eha.thermal.lumped { heat_capacity = "4 kJ/K", conductance = "1 W/K" }
  local hy = eha.actuator(ys):holding { force = "50 kN", hold = "30 s", window = "0.5 s" }
  local ry = hy.result
  t:min("ST-TH-HOT", "30 s of holding 50 kN heat the oil (K)", ry:final("T_oil") - ry:value("T_oil", 0), 3)
  t:max("ST-TH-THIN", "the viscosity falls as it heats (end over start)", ry:final("viscosity") / ry:value("viscosity", 0), 0.95)
  t:min("ST-TH-LEAK", "the gear pump leaks more at the end than after the ramp (W)", ry:final("P_pump_leakage"),
        ry:value("P_pump_leakage", 1) * 1.01)
end)

-- the message of a call that must fail
local function refused(f)
  local ok, msg = pcall(f)
  return not ok and tostring(msg) or nil
end

test.procedure("studies: bad input is refused with the value named", function(t)
  local cases = {
    { "ST-BAD-SHARES", "shares that do not sum to 1", "sum to 0.9, not 1", function()
      eha.mission(lin_act, { segments = { { share = 0.5, load = "l", speed = "s" }, { share = 0.4, load = "l", speed = "s" } },
                             levels = { load = { l = "1 kN" }, speed = { s = "hold" } } }) end },
    { "ST-BAD-LEVEL", "an unknown level", "speed level 'fast' is not one of levels.speed (s)", function()
      eha.mission(lin_act, { segments = { { share = 1, load = "l", speed = "fast" } },
                             levels = { load = { l = "1 kN" }, speed = { s = "hold" } } }) end },
    { "ST-BAD-SHARE", "a share above 1", "share 1.5 is out of range", function()
      eha.mission(lin_act, { segments = { { share = 1.5, load = "l", speed = "s" } },
                             levels = { load = { l = "1 kN" }, speed = { s = "hold" } } }) end },
    { "ST-BAD-STROKE", "an amplitude beyond the stroke", "leaves the stroke", function()
      lin_act:load_spectrum { amplitude = "150 mm", frequency = "1 Hz" } end },
    { "ST-BAD-FREQ", "a zero frequency", "'frequency' = 0 Hz must be > 0", function()
      lin_act:load_spectrum { amplitude = "1 mm", frequency = 0 } end },
    { "ST-BAD-SRC", "a source efficiency above 1", "efficiency 1.2 is out of range (accepted: (0, 1]", function()
      lin_act:load_spectrum { amplitude = "1 mm", frequency = 1, source = 1.2 } end },
    { "ST-BAD-KEY", "an unknown option", "unknown", function()
      lin_act:load_spectrum { amplitude = "1 mm", frequency = 1, periodz = 3 } end },
    { "ST-BAD-DIM", "a load with the wrong dimension", "load", function()
      lin_act:load_spectrum { amplitude = "1 mm", frequency = 1, load = "3 m" } end },
    { "ST-BAD-VSTEP", "a step with no change", "there is no step", function()
      lin_act:velocity_step { from = "1 mm/s", to = "1 mm/s" } end },
    { "ST-BAD-HOLD", "holding without a force", "give 'forces'", function() lin_act:holding {} end },
    { "ST-BAD-WINDOW", "a window longer than the hold", "'window' = 3 s is out of range", function()
      lin_act:holding { force = 0, window = "3 s" } end },
  }
  for _, c in ipairs(cases) do
    local msg = refused(c[4])
    t:truth(c[1], c[2] .. " is refused: " .. tostring(msg), msg ~= nil and msg:find(c[3], 1, true) ~= nil,
            msg and ("expected '" .. c[3] .. "' in the message") or "it was accepted")
  end
  -- a script's error points at its own line
  local msg = refused(function()
    eha.mission(lin_act, { segments = { { share = 0.2, load = "l", speed = "s" } }, levels = { load = { l = 1 }, speed = { s = "hold" } } })
  end)
  t:truth("ST-BAD-WHERE", "a mission's error names the script's line: " .. tostring(msg), msg ~= nil and msg:find("studies.lua:%d+:") ~= nil)
end)
