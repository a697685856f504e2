-- Issue 14's benchmark model (examples/position_servo.lua) and what it
-- needed: supply.pump (pump leakage, a relief valve with a lag and an
-- orifice law), lines given as false (a direct connection), a stated start
-- (start = { x, pressure }), anti_windup = false.  Run by tests/position_servo.t
-- beside the examples.
local eha = require "ehalab"
local test = require "ehalab.test"
local ps = require "position_servo"

local act = ps.actuator

-- max |x_a - x_b| over the common samples, and where
local function max_diff(ra, rb, name)
  local a, b, t = ra:series(name or "x"), rb:series(name or "x"), ra:series("t")
  local e, te = 0, 0
  for k = 1, math.min(#a, #b) do
    local d = math.abs(a[k] - b[k])
    if d > e then e, te = d, t[k] end
  end
  return e, te
end

-- the trapezoid integral of f(k) over the samples of r
local function trapz(r, f)
  local t, s = r:series("t"), 0
  for k = 2, #t do s = s + 0.5 * (f(k) + f(k - 1)) * (t[k] - t[k - 1]) end
  return s
end

-- the benchmark's spec with some components changed, built again
local function build(changes)
  local s = {}
  for k, v in pairs(act:spec()) do s[k] = v end
  for k, v in pairs(changes) do s[k] = v end
  return eha.actuator(s)
end

-- the error message of fn(...), "" when it did not fail
local function err(fn, ...)
  local ok, msg = pcall(fn, ...)
  return ok and "" or tostring(msg)
end

test.procedure("Position servo: a converged reference, and the default run against it", function(t)
  -- the reference at rtol 1e-10, its own convergence against 1e-9: the
  -- difference bounds the reference's error (each decade of rtol cuts the
  -- error by ~8 here, so 1e-10 is well inside what 1e-9 differs by)
  local ref = assert(ps.run { rtol = 1e-10 })
  local r9 = assert(ps.run { rtol = 1e-9 })
  local e9, t9 = max_diff(ref, r9)
  print(string.format("reference: rtol 1e-10, %d steps; rtol 1e-9 differs by at most %.3g m (at %.4f s)",
    ref.stats.steps, e9, t9))
  t:max("PS-REF-CONV", "reference convergence: max |x(1e-9) - x(1e-10)| over 3 s (m)", e9, 1e-5)
  local rows = {}
  for _, rt in ipairs { 1e-3, 1e-4, 1e-5, 1e-6 } do
    local r = assert(ps.run { rtol = rt })
    local e, te = max_diff(ref, r)
    rows[#rows + 1] = string.format("  rtol %-6g %6d steps %6d RHS %7.1f ms  max |x - x_ref| %.3g m = %.3g %% of the step (at %.4f s)",
      rt, r.stats.steps, r.stats.rhs_calls, r.stats.wall_time * 1e3, e, 100 * e / ps.step, te)
    if rt == 1e-6 then
      -- the issue's accuracy: within 1 % of the 0.5 m step
      t:max("PS-REF-DEFAULT", "default rtol (1e-6): max |x - x_ref| over 3 s within 1 % of the 0.5 m step (m)", e,
            0.01 * ps.step)
    end
  end
  print("against the reference (the largest error falls where the rod stops at 0.7 m, ~1.07 s):")
  print(table.concat(rows, "\n"))
end)

test.procedure("Position servo: the parts issue 14 added", function(t)
  local r = assert(ps.run { duration = "1.2 s" })
  -- the layout: no port nodes without lines, the relief's opening a state
  local lin = act:linearize {}
  local has = {}
  for _, s in ipairs(lin.states) do has[s] = true end
  t:truth("PS-NO-PP", "no pressure line: no p_P state (port P is the supply node)", not has.p_P)
  t:truth("PS-NO-PT", "no return line: no p_T state (port T is the tank)", not has.p_T)
  t:truth("PS-XR", "the relief's lag: relief_opening is a state", has.relief_opening == true)
  local terms = {}
  for _, term in ipairs(r.ledger) do terms[term.name] = term.kind end
  t:truth("PS-NO-LINES", "the ledger has no line terms", terms.pressure_line == nil and terms.return_line == nil)
  t:truth("PS-LEAK-TERM", "the ledger has the pump leakage as a loss", terms.supply_pump_leakage == "loss")
  local pP, pS = r:series("p_P"), r:series("p_S")
  local dmax = 0
  for k = 1, #pP do dmax = math.max(dmax, math.abs(pP[k] - pS[k])) end
  t:max("PS-PP-IS-PS", "p_P is p_S all through the run: max |p_P - p_S| (Pa)", dmax, 0)
  t:near("PS-PT-IS-TANK", "p_T is the tank's 0.1 MPa (Pa)", r:final("p_T"), 0.1e6, 1e-9)
  -- the leakage's loss is C_l dp^2, integrated apart from the samples
  local e_leak = trapz(r, function(k) return 1e-12 * (pS[k] - 0.1e6) ^ 2 end)
  t:near("PS-LEAK-E", "pump leakage energy against C_l (p_S - p_res)^2 integrated (J)", r:final("E_supply_pump_leakage"),
         e_leak, 1e-4 * e_leak)
  t:max("PS-LEAK-BAL", "energy balance residual with the leakage, no lines", math.abs(r.balance.relative), 1e-6)
  -- the start: at x = 0, every pressure at 0.1 MPa, the relief shut
  local x, pa, xr = r:series("x"), r:series("p_A"), r:series("relief_opening")
  t:truth("PS-START", "the run starts at x = 0 with p_A = p_S = 0.1 MPa and the relief shut",
          x[1] == 0 and pa[1] == 0.1e6 and pS[1] == 0.1e6 and xr[1] == 0)
  -- a plain PI: anti_windup = false never holds the integral, although the
  -- output is clamped at +-10 mm through the 0.5 m step (0.0264 x 0.5 m = 13 mm)
  t:truth("PS-LIMITED", "the controller's output reaches its +-10 mm limit", r:max("u_ctrl") > 0.0132)
  -- (the command's integral in closed form: sampled, its jump at 1 s would cost the trapezoid 2.5e-5 m s)
  local xs = r:series("x")
  local ie = 0.2 * 1 + 0.7 * (r:final("t") - 1) - trapz(r, function(k) return xs[k] end)
  t:near("PS-PI-PLAIN", "anti_windup = false: the integral is the integral of the error (m s)", r:final("error_integral"),
         ie, 1e-4 * math.abs(ie))
  local held = assert(act:with { ["control.anti_windup"] = 1 }:run { command = eha.signal.step { from = 0.2, to = 0.7, at = 1 },
    duration = "1.2 s", dt = "0.1 ms", start = { x = 0, pressure = 0.1e6 } })
  t:truth("PS-PI-HELD", "anti_windup = 1 holds it while the output is limited (a different integral)",
          math.abs(held:final("error_integral") - ie) > 1e-3 * math.abs(ie))
  t:truth("PS-AW-BOOL", "anti_windup takes false and true (0 and 1 in the spec)",
          act:spec().control.anti_windup == 0 and eha.control.pi { kp = 1, voltage_gain = 1, anti_windup = true }.anti_windup == 1)
  -- the relief's lag shows at switch-on: the supply overshoots its steady rise further with it
  local sp = {}
  for k, v in pairs(act:spec().supply) do if k ~= "kind" and k ~= "time_constant" then sp[k] = v end end
  local static = build { supply = eha.supply.pump(sp) }
  local function peak(a)
    local rr = assert(a:run { mode = "open", command = 0, duration = "30 ms", dt = "0.01 ms", start = { pressure = 0.1e6 } })
    return rr:max("p_S")
  end
  local p_lag, p_static = peak(act), peak(static)
  print(string.format("switch-on overshoot of p_S: %.2f MPa with the 1 ms lag, %.2f MPa static (steady %.2f MPa)",
    p_lag * 1e-6, p_static * 1e-6, (ps.relief_steady() + 0.1e6) * 1e-6))
  t:truth("PS-LAG", "the relief's 1 ms lag lets the supply overshoot further at switch-on", p_lag > p_static + 0.1e6)
  -- act:with keeps the direct connection
  local w = act:with { ["supply.p_open"] = "21 MPa" }
  t:truth("PS-WITH", "act:with on a direct connection keeps pressure_line = false", w:spec().pressure_line == false
          and w:spec().return_line == false)
end)

test.procedure("Position servo: bad input names the component, the parameter, the value and the range", function(t)
  local function pump(p)
    local base = { displacement = "25e-5 m^3/rev", speed = "200 rad/s", volume = 1e-3, p_open = "20 MPa" }
    for k, v in pairs(p) do base[k] = v end
    return eha.supply.pump(base)
  end
  local m = err(eha.supply.pump, { speed = "200 rad/s", volume = 1e-3, p_open = "20 MPa" })
  t:truth("PS-BAD-DISP", "supply.pump without a displacement", m:find("supply.pump", 1, true) and m:find("displacement", 1, true), m)
  m = err(pump, { p_open = "-1 MPa" })
  t:truth("PS-BAD-POPEN", "supply.pump: p_open < 0", m:find("p_open", 1, true) and m:find("-1e+06", 1, true) and m:find("> 0", 1, true), m)
  m = err(pump, { time_constant = 0 })
  t:truth("PS-BAD-TAU", "supply.pump: time_constant 0", m:find("time_constant", 1, true) and m:find("> 0", 1, true), m)
  m = err(pump, { leakage = -1e-12 })
  t:truth("PS-BAD-LEAK", "supply.pump: a negative leakage", m:find("leakage", 1, true) and m:find(">= 0", 1, true), m)
  m = err(pump, { k_cs = 0 })
  t:truth("PS-BAD-KCS", "supply.pump: k_cs 0", m:find("k_cs", 1, true) and m:find("> 0", 1, true), m)
  m = err(pump, { efficiency = 1.5 })
  t:truth("PS-BAD-EFF", "supply.pump: an efficiency above 1", m:find("efficiency", 1, true) and m:find("<= 1", 1, true), m)
  m = err(pump, { speed = "10 Hz" })
  t:truth("PS-BAD-HZ", "supply.pump: a speed in Hz is refused as ambiguous", m:find("speed", 1, true) ~= nil, m)

  m = err(build, { pressure_line = true })
  t:truth("PS-BAD-LINE", "pressure_line = true: a line or false", m:find("pressure_line", 1, true) and m:find("false", 1, true), m)
  m = err(build, { pressure_line = false, supply = eha.supply.compensated { p_set = "20 MPa", q_max = "8 L/s" } })
  t:truth("PS-BAD-DIRECT", "no pressure line to a static characteristic: refused, naming the supply",
          m:find("supply.compensated", 1, true) and m:find("volume", 1, true), m)
  m = err(build, { supply = eha.supply.constant { pressure = "20 MPa" } })
  t:truth("PS-DIRECT-CONST", "no pressure line to a constant supply is fine", m == "", m)

  local cmd = eha.signal.step { from = 0.2, to = 0.7, at = 1 }
  local function run(start) return act:run { command = cmd, duration = "1 ms", start = start } end
  m = err(run, { x = "2 m" })
  t:truth("PS-BAD-START-X", "start.x outside the stroke", m:find("'x' = 2 m", 1, true) and m:find("0 .. 1 m", 1, true), m)
  m = err(run, { pressure = "-1 MPa" })
  t:truth("PS-BAD-START-P", "start.pressure below the vapour pressure", m:find("'pressure' = -1e+06 Pa", 1, true) ~= nil, m)
  m = err(run, { pressur = 1e5 })
  t:truth("PS-BAD-START-KEY", "start: an unknown key, with a suggestion", m:find("pressure", 1, true) ~= nil, m)
  m = err(run, 5)
  t:truth("PS-BAD-START-TYPE", "start must be a table", m:find("'start' must be a table", 1, true) ~= nil, m)
  local sm = require "frischemeier_eha_sm"
  m = err(sm.actuator.step, sm.actuator, { to = "5 mm", duration = "1 ms", start = { pressure = 1e5 } })
  t:truth("PS-BAD-START-EHA", "start.pressure on an EHA: refused, saying which architecture has it", m:find("cva", 1, true) ~= nil, m)
  local r = assert(sm.actuator:step { to = "5 mm", duration = "0.05 s", start = { x = "2 mm" } })
  -- (the rest there, as at a command: the EHA-SM's P law holds its rod 1.2 um short of it)
  t:near("PS-START-EHA-X", "start.x on an EHA: the rod starts at rest there (m)", r:series("x")[1], 0.002, 1e-5)
  m = err(eha.control.pi, { kp = 1, voltage_gain = 1, anti_windup = "no" })
  t:truth("PS-BAD-AW", "anti_windup as a string is refused", m:find("anti_windup", 1, true) ~= nil, m)
end)
