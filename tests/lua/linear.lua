-- Linear models of Frischemeier's EHA-SM and EHA-SP examples (act:linearize,
-- issue 9 item 2): eigenvalue tables, and properties that follow from the
-- examples' own specifications.  Run by tests/linear.t with the examples
-- beside it.
local eha = require "ehalab"
local test = require "ehalab.test"

local sm = require "frischemeier_eha_sm"
local sp = require "frischemeier_eha_sp"

local F_1 = 48.75e3          -- N: the OP1 load of both examples (3.9 kW at 80 mm/s)

local function eigen_table(title, lin)
  print(string.format("%s (%s): %s", title, lin.friction, lin.modes))
  print(string.format("  %12s %12s %10s %9s  %-18s %s", "re (1/s)", "im (rad/s)", "f (Hz)", "zeta", "state", "participant"))
  for _, e in ipairs(lin.eigen) do
    print(string.format("  %12.5g %12.5g %10.4g %9s  %-18s %s (%.2f)", e.re, e.im, e.f,
      e.zeta and string.format("%.4g", e.zeta) or "-", e.state, e.participant, e.participation[e.participant]))
  end
end

-- the sealed circuit's mean pressure: no case drain, no external leakage and
-- the make-up check valves closed, so the oil in the circuit is constant and
-- p_A + p_B is an eigenvalue 0 that moves p_A and p_B alike
local function mean_pressure(e)
  return math.abs(e.re) < 1e-9 and e.im == 0 and math.abs(e.participation.p_A - 0.5) < 0.1
    and math.abs(e.participation.p_B - 0.5) < 0.1
end

-- the first mode of the list that is not the mean pressure
local function slowest(lin)
  for _, e in ipairs(lin.eigen) do
    if not mean_pressure(e) then return e end
  end
end

-- the complex mode nearest a frequency (Hz)
local function complex_near(lin, f)
  local best
  for _, e in ipairs(lin.eigen) do
    if e.im > 0 and (not best or math.abs(e.f - f) < math.abs(best.f - f)) then best = e end
  end
  return best
end

-- sqrt(2 beta A^2 / (V m)): the oil of both sides, V = V_0 + A stroke / 2 each at mid-stroke, as springs
-- on the moved mass (the rotor reflected to the rod, J (A/D)^2, is ~40 t against 1 t: it barely moves)
local function hydraulic_hz(spec)
  local c = spec.cylinder
  local V = c.dead_volume + c.line_volume + c.area * c.stroke / 2
  return math.sqrt(2 * spec.fluid.bulk_modulus * c.area ^ 2 / (V * spec.load.mass)) / (2 * math.pi)
end

local cases = {
  { name = "EHA-SM", tag = "SM", act = sm.actuator },
  { name = "EHA-SP", tag = "SP", act = sp.actuator },
}

test.procedure("linear models: eigenvalue tables at rest and at the OP1 load", function(t)
  for _, c in ipairs(cases) do
    for _, fr in ipairs { "operating_point", "sliding" } do
      for _, load in ipairs { 0, F_1 } do
        local what = string.format("%s, %s, %.2f kN", c.name, fr, load / 1e3)
        local id = string.format("%s-%s-%s", c.tag, fr == "sliding" and "SLIDE" or "OP", load > 0 and "F1" or "REST")
        local lin = c.act:linearize { friction = fr, load = load }
        eigen_table(what, lin)
        local sorted = true
        for k = 2, #lin.eigen do sorted = sorted and lin.eigen[k].wn >= lin.eigen[k - 1].wn end
        t:truth("LIN-TABLE-" .. id, what .. ": one eigenvalue per state, by natural frequency",
                #lin.eigen == #lin.states and sorted)
        -- the rod stuck at rest, as the modes say; sliding when asked (the default)
        t:truth("LIN-MODE-" .. id, what .. ": the modes name the rod's mode",
                lin.modes:find(fr == "sliding" and "rod: stuck (break-away 1500 N), taken as sliding"
                               or "rod: stuck (break-away 1500 N): x and v do not move", 1, true) ~= nil, lin.modes)
        -- the side pressures carry the load at the operating point: (p_A - p_B) A = F
        local op = lin.operating_point
        t:near("LIN-OP-" .. id, what .. ": (p_A - p_B) A at the operating point (N)",
               (op.p_A - op.p_B) * c.act:spec().cylinder.area, load, 1e-6 * F_1)
        local mp = 0
        for _, e in ipairs(lin.eigen) do if mean_pressure(e) then mp = mp + 1 end end
        t:truth("LIN-MP-" .. id, what .. ": one mode is the sealed circuit's mean pressure", mp == 1, tostring(mp))
      end
    end
    -- the default is sliding
    t:truth("LIN-DEFAULT-" .. c.tag, c.name .. ": friction = \"sliding\" by default", c.act:linearize {}.friction == "sliding")
  end
end)

test.procedure("linear models: the stuck rod does not move", function(t)
  for _, c in ipairs(cases) do
    local lin = c.act:linearize { friction = "operating_point" }
    -- x and v have zero rows: two more zero eigenvalues, and no gain to x
    local zeros = 0
    for _, e in ipairs(lin.eigen) do if e.wn < 1e-9 then zeros = zeros + 1 end end
    t:truth("LIN-STUCK-Z-" .. c.tag, c.name .. ": stuck, the rod's x and v and the mean pressure are three zero eigenvalues",
            zeros == 3, tostring(zeros))
    local b = lin:bode { 1 }
    t:max("LIN-STUCK-G-" .. c.tag, c.name .. ": stuck, the rod does not follow the command (gain at 1 Hz)", b.gain[1], 1e-12)
  end
end)

test.procedure("linear models: stability and the loop gain", function(t)
  -- the EHA-SM: K_v = K_DC D / (K_M A) from its own parameters (15 1/s)
  local s = sm.actuator:spec()
  local Kv = s.control.voltage_gain * s.pump.displacement / (s.motor.k_m * s.cylinder.area)
  local lin = sm.actuator:linearize {}
  local e = slowest(lin)
  t:near("LIN-SM-KV", string.format("EHA-SM: the slowest closed-loop pole is -K_v = -%.4g 1/s (10 %%)", Kv), -e.re, Kv, 0.1 * Kv)
  t:truth("LIN-SM-KV-X", "EHA-SM: ... a real pole, the rod position's", e.im == 0 and e.participant == "x", e.participant)
  -- its hydraulic mode: the closed form sqrt(2 beta A^2 / (V m)) within 10 %
  local fh = hydraulic_hz(s)
  local h = complex_near(lin, fh)
  t:near("LIN-SM-HYD", string.format("EHA-SM: hydraulic mode near sqrt(2 beta A^2/(V m)) = %.4g Hz", fh), h.f, fh, 0.1 * fh)
  t:truth("LIN-SM-HYD-V", "EHA-SM: ... the rod velocity's mode", h.participant == "v", h.participant)
  -- the position loop takes its damping from the hydraulic mode: less at K_v = 15 than at 5; at 5 every
  -- mode but the mean pressure decays (the example's 15 1/s relies on the Coulomb friction that the
  -- sliding model drops: see the note)
  local low = sm.build { kv = 5 }:linearize {}
  local hl = complex_near(low, fh)
  t:max("LIN-SM-ZETA", "EHA-SM: the loop takes damping from the hydraulic mode (zeta at K_v = 15 - at K_v = 5)",
        h.zeta - hl.zeta, 0)
  t:note(string.format("EHA-SM hydraulic mode, sliding, Coulomb friction dropped: %.2f Hz, zeta %.4f at K_v = 15 1/s, "
                       .. "%.4f at K_v = 5 1/s", h.f, h.zeta, hl.zeta))
  for _, c in ipairs { { "EHA-SM K_v = 5", low, "SM-KV5" }, { "EHA-SP", sp.actuator:linearize {}, "SP" },
                       { "EHA-SP at 48.75 kN", sp.actuator:linearize { load = F_1 }, "SP-F1" } } do
    local worst = -math.huge
    for _, m in ipairs(c[2].eigen) do
      if not mean_pressure(m) then worst = math.max(worst, m.re) end
    end
    t:max("LIN-STABLE-" .. c[3], c[1] .. ": largest real part but the mean pressure's (1/s), a stable P loop", worst, -1e-3)
  end

  -- the EHA-SP: K_v = K_Vg w / A, and the servopump's PT2 (wn, zeta) in the loop:
  -- the real root of s (s^2 + 2 zeta wn s + wn^2) + K_v wn^2 = 0 (Newton from -K_v)
  local p = sp.actuator:spec()
  local lp = sp.actuator:linearize {}
  local Kvs = p.control.displacement_gain * lp.operating_point.w / p.cylinder.area
  local wn, z = p.pump.wn, p.pump.zeta
  local r = -Kvs
  for _ = 1, 50 do
    local f = r * (r * r + 2 * z * wn * r + wn * wn) + Kvs * wn * wn
    local df = 3 * r * r + 4 * z * wn * r + wn * wn
    r = r - f / df
  end
  local es = slowest(lp)
  t:near("LIN-SP-KV", string.format("EHA-SP: the slowest pole is the loop's real root %.4g 1/s (K_v = %.4g 1/s and "
         .. "the servopump's PT2; 5 %%)", r, Kvs), es.re, r, 0.05 * math.abs(r))
  local fs = hydraulic_hz(p)
  local hs = complex_near(lp, fs)
  t:near("LIN-SP-HYD", string.format("EHA-SP: hydraulic mode near sqrt(2 beta A^2/(V m)) = %.4g Hz", fs), hs.f, fs, 0.1 * fs)
end)

test.procedure("linear models: frequency response", function(t)
  local lin = sm.actuator:linearize { outputs = { "x", "dp" } }
  local e = slowest(lin)
  local fc = -e.re / (2 * math.pi)
  local b = lin:bode { 1e-3, fc, "1 kHz" }
  t:near("LIN-BODE-DC", "EHA-SM: x/x_ref at 1 mHz (the P loop holds the command)", b.gain[1], 1, 1e-3)
  -- a first-order loop below the hydraulic mode: -3 dB and -45 degrees at its pole
  t:near("LIN-BODE-FC-G", string.format("EHA-SM: gain at the pole's frequency %.3g Hz (dB)", fc), b.gain_db[2], -3.01, 0.5)
  t:near("LIN-BODE-FC-P", "EHA-SM: phase there (deg)", b.phase[2], -45, 5)
  t:max("LIN-BODE-HF", "EHA-SM: far above the hydraulic mode the gain falls (dB at 1 kHz)", b.gain_db[3], -60)
  t:truth("LIN-BODE-IO", "EHA-SM: the Bode names its input and output", b.input == "command" and b.output == "x")
  -- the load pressure carries a slow load change: d(dp)/dF = 1/A
  local bl = lin:bode({ 1e-3 }, { input = "load", output = "dp" })
  t:near("LIN-BODE-LOAD", "EHA-SM: d(dp)/dF A at 1 mHz", bl.gain[1] * sm.actuator:spec().cylinder.area, 1, 1e-3)
  -- the EHA-SP far above its modes (the fastest at ~68 Hz): x/x_ref falls with the relative degree 5 of
  -- its chain (the servopump's PT2, then p_A - p_B, v and x, each an integrator): -100 dB per decade and a
  -- phase unwrapped to -450 degrees; 200 points per decade keep every step between neighbours small
  local lp = sp.actuator:linearize {}
  local f = {}
  for k = 1, 801 do f[k] = 0.1 * 10 ^ ((k - 1) / 200) end
  local bb = lp:bode(f)
  local jump = 0
  for k = 2, #f do jump = math.max(jump, math.abs(bb.phase[k] - bb.phase[k - 1])) end
  t:max("LIN-BODE-STEP", "EHA-SP: largest phase step between neighbours, 0.1 Hz to 1 kHz (deg)", jump, 45)
  t:near("LIN-BODE-PHASE", "EHA-SP: phase at 1 kHz, unwrapped (deg)", bb.phase[#f], -450, 10)
  t:near("LIN-BODE-SLOPE", "EHA-SP: gain slope from 500 Hz to 1 kHz (dB per decade)",
         (bb.gain_db[#f] - bb.gain_db[#f - 60]) / 0.3, -100, 5)
  t:within("LIN-BODE-LOW", "EHA-SP: phase at 0.1 Hz, a small lag where the unwrapping starts (deg)", bb.phase[1], -10, 0)
end)

test.procedure("linear models: the steps do not matter", function(t)
  for _, c in ipairs(cases) do
    local l0 = c.act:linearize {}
    local worst = 0
    for _, rel in ipairs { 0.5e-6, 2e-6 } do
      local l1 = c.act:linearize { rel_step = rel }
      for k, e in ipairs(l0.eigen) do
        local d = math.sqrt((l1.eigen[k].re - e.re) ^ 2 + (l1.eigen[k].im - e.im) ^ 2) / math.max(e.wn, 1)
        worst = math.max(worst, d)
      end
    end
    t:max("LIN-STEP-" .. c.tag, c.name .. ": halving or doubling the Jacobian steps moves the eigenvalues by (relative)",
          worst, 1e-6)
  end
end)

test.procedure("linear models: bad input", function(t)
  local act = sm.actuator
  local function err_of(f, ...)
    local ok, msg = pcall(f, ...)
    return not ok and tostring(msg) or ""
  end
  local cases_bad = {
    { "at", function() return act:linearize { at = "60 mm" } end,
      "linear.lua:%d+: linearize: 'at' = 60 mm is outside the stroke %[%-50, 50%] mm" },
    { "output", function() return act:linearize { outputs = { "x", "p_a" } } end,
      "unknown output 'p_a' %(did you mean 'p_A'%?%)" },
    { "option", function() return act:linearize { frition = "sliding" } end, "friction" },
    { "friction", function() return act:linearize { friction = "stuck" } end,
      "'friction' must be \"sliding\"" },
    { "load", function() return act:linearize { load = "150 kN" } end, "no equilibrium under the initial load of 150000 N" },
    { "unit", function() return act:linearize { at = "3 bar" } end, "linearize: option 'at'" },
    { "empty", function() return act:linearize {}:bode {} end, "bode: the frequency list is empty" },
    { "negative", function() return act:linearize {}:bode { 1, -2 } end, "bode: frequency 2 = %-2 Hz must be > 0 Hz" },
    { "rad/s", function() return act:linearize {}:bode { "10 rad/s" } end, "is an angular rate %(1.59155 Hz%)" },
    { "bode output", function() return act:linearize {}:bode({ 1 }, { output = "p_A" }) end,
      "bode: unknown output 'p_A'; the linear model has x" },
  }
  for _, c in ipairs(cases_bad) do
    local msg = err_of(c[2])
    t:truth("LIN-BAD-" .. c[1]:upper():gsub("[^%w]", "-"), "refused with a clear message: " .. c[1], msg:find(c[3]) ~= nil, msg)
    print("  " .. c[1] .. ": " .. msg)
  end
end)
