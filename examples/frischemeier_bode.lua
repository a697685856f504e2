-- Frischemeier's Fig. 8: the frequency responses of the EHA-SM and the
-- EHA-SP at an amplitude of 2 % of x_max, against an upper gain bound that
-- falls by 12 dB per decade from 4 Hz; with and without the parallel
-- damping cylinder.  Beside each sine-dwell Bode of the nonlinear model, the
-- Bode of the same actuator linearised at rest, its eigenvalues, and Yang
-- 2024's closed-form hydraulic natural frequency of the power element.
--
--   ehalab --out DIR run examples/frischemeier_bode.lua   the figures, the tables, PASS/FAIL
--   ehalab test examples/frischemeier_bode.lua            the same checks as TAP
--
-- The paper draws the bound but gives neither its level below the corner
-- nor its low-frequency end; both are stated below.
local eha = require "ehalab"
local test = require "ehalab.test"
local sm = require "frischemeier_eha_sm"
local sp = require "frischemeier_eha_sp"

-- x_hat = 0.02 x_max (5.5), x_max the largest deflection from mid-stroke:
-- 2 % of 50 mm.  (2 % of the stop-to-stop stroke would be 2 mm.)
local x_max = sm.requirement.stroke / 2
local amplitude = 0.02 * x_max

-- The upper bound h_u (Fig. 4b, 8): -12 dB per decade from 4 Hz.  Below the
-- corner it is drawn flat; +1 dB there (not given) lets a position loop's
-- unit gain and a slight peaking pass, and nothing that rises into a
-- resonance.
local bound = { corner = "4 Hz", slope = -12, level = 1 }
local corner_hz = 4

-- 25 frequencies, 0.1 to 30 Hz (the range of Fig. 8), log spaced
local sweep = { from = "0.1 Hz", to = "30 Hz", n = 25 }

local cases = {
  { id = "SM", name = "EHA-SM", act = sm.actuator },
  { id = "SM-DAMPED", name = "EHA-SM, damping cylinder engaged", act = sm.damped },
  { id = "SP", name = "EHA-SP", act = sp.actuator },
  { id = "SP-DAMPED", name = "EHA-SP, damping cylinder engaged", act = sp.damped },
}

-- a dense log grid for the linear model's curve and the bound's line
local function log_grid(f1, f2, n)
  local f = {}
  for i = 1, n do f[i] = f1 * (f2 / f1) ^ ((i - 1) / (n - 1)) end
  return f
end
local dense = log_grid(0.1, 30, 121)

local function bound_db(f)
  return f <= corner_hz and bound.level or bound.level + bound.slope * math.log(f / corner_hz, 10)
end

-- the modes of a linear model as table lines
local function eigen_table(lin)
  local lines = { string.format("  %12s %12s %9s %8s  %s", "re [1/s]", "im [rad/s]", "f [Hz]", "zeta", "state (participating)") }
  for _, e in ipairs(lin.eigen) do
    -- a zero eigenvalue (the sealed circuit's mean pressure) has no damping ratio
    local zeta = e.wn > 1e-9 and string.format("%8.4f", e.zeta) or string.format("%8s", "-")
    lines[#lines + 1] = string.format("  %12.5g %12.5g %9.4g %s  %s (%s)", e.re, e.im, e.f, zeta, e.state,
                                      e.participant or "")
  end
  return table.concat(lines, "\n")
end

-- the hydraulic mode of a linear model: the oscillatory mode the rod's velocity takes part in most
local function hydraulic_mode(lin)
  local best
  for _, e in ipairs(lin.eigen) do
    if e.im > 0 and e.participant == "v" and (best == nil or e.f < best.f) then best = e end
  end
  return best
end

local computed = {}
for _, c in ipairs(cases) do
  local b = assert(c.act:bode { frequencies = sweep, amplitude = amplitude })
  local lin = c.act:linearize {}
  local lb, lbp = lin:bode(dense), lin:bode(b.frequency)
  local hm = c.act:hydraulic_model()
  local by = {}
  for i, f in ipairs(dense) do by[i] = bound_db(f) end
  local file = "frischemeier_bode_" .. c.id:lower() .. ".png"
  local path, why = eha.plot {
    title = string.format("%s: x_hat = %.0f mm (2 %% of x_max), Frischemeier Fig. 8", c.name, amplitude * 1e3),
    xlabel = "f [Hz]", logx = true, output = file,
    panels = {
      { ylabel = "gain [dB]", series = {
          { label = "sine dwell (nonlinear)", x = b.frequency, y = b.gain_db, points = true },
          { label = "linearised at rest (" .. lin.friction .. ")", x = lb.frequency, y = lb.gain_db },
          { label = "upper bound: -12 dB/decade from 4 Hz", x = dense, y = by } } },
      { ylabel = "phase [deg]", series = {
          { label = "sine dwell (nonlinear)", x = b.frequency, y = b.phase, points = true },
          { label = "linearised", x = lb.frequency, y = lb.phase } } },
    },
  }
  computed[#computed + 1] = { case = c, bode = b, lin = lin, lin_at = lbp, hm = hm, figure = path or ("not drawn: " .. tostring(why)) }
end

-- ------------------------------------------------------------ procedures

test.procedure("Fig. 8: the upper bound at 2 % of x_max", function(t)
  for _, r in ipairs(computed) do
    local b = r.bode
    t:truth("FB-" .. r.case.id .. "-RUN", r.case.name .. ": every frequency simulated", b.failed == nil or #b.failed == 0,
            b.failed and b.failed[1] and b.failed[1].message)
    t:bode_upper("FB-" .. r.case.id .. "-UPPER", r.case.name .. ": gain within -12 dB/decade from 4 Hz", b, bound)
    t:note(string.format("# %s: -3 dB at %.3g Hz, -90 deg at %.3g Hz, peak %.2f dB; %d workers, %.2f s; figure %s",
                         r.case.name, b.bandwidth, b.f_phase90, b.peak.gain_db, b.workers, b.wall_time, r.figure))
  end
end)

-- Where the actuator behaves linearly -- the fundamental explains 99.9 % of
-- the motion -- the sine dwell and the linearised model must tell the same
-- Bode: this is what makes either of them trustworthy.  Above about 15 Hz
-- the motion at 1 mm is small enough that the rod's Coulomb friction and
-- the motor's current limit shape it (THD rises, the phase drops), which the
-- linear model cannot know.
test.procedure("sine dwell and linearisation agree where the actuator is linear", function(t)
  for _, r in ipairs(computed) do
    local b, l = r.bode, r.lin_at
    local dg, dp, fmax = 0, 0, 0
    for i = 1, b.n do
      if b.explained[i] >= 0.999 and b.thd[i] <= 0.01 then
        dg = math.max(dg, math.abs(b.gain_db[i] - l.gain_db[i]))
        dp = math.max(dp, math.abs(b.phase[i] - l.phase[i]))
        fmax = math.max(fmax, b.frequency[i])
      end
    end
    t:min("FB-" .. r.case.id .. "-LINEAR-RANGE", r.case.name .. ": highest frequency where the response is linear", fmax, 5)
    t:max("FB-" .. r.case.id .. "-LIN-GAIN", r.case.name .. ": |gain difference| there (dB)", dg, 0.5)
    t:max("FB-" .. r.case.id .. "-LIN-PHASE", r.case.name .. ": |phase difference| there (deg)", dp, 5)
  end
end)

-- Yang's hydraulic natural frequency holds the low side at the boost
-- pressure (his eq. 42 compresses one chamber, V_t/2); in these circuits both
-- sides are sealed by closed check valves and both compress, which doubles
-- the stiffness: the eigenvalue must sit sqrt(2) above Yang's figure.
test.procedure("eigenvalues beside Yang's hydraulic natural frequency", function(t)
  for _, r in ipairs(computed) do
    if r.case.id == "SM" or r.case.id == "SP" then
      t:note("# " .. r.case.name .. " linearised at rest, " .. r.lin.friction .. "; modes: " .. r.lin.modes)
      for line in eigen_table(r.lin):gmatch("[^\n]+") do t:note("#" .. line) end
      local hm, e = r.hm, hydraulic_mode(r.lin)
      t:truth("FB-" .. r.case.id .. "-HMODE", r.case.name .. ": a hydraulic mode (the rod's velocity oscillating)", e ~= nil)
      if e then
        t:note(string.format("# %s: hydraulic mode %.2f Hz, zeta %.4f; %s: f_h = %.2f Hz, zeta_h = %.4f, velocity gain %.4g %s",
                             r.case.name, e.f, e.zeta, hm.formula, hm.f_h, hm.zeta_h, hm.velocity_gain, hm.velocity_gain_unit))
        t:near("FB-" .. r.case.id .. "-YANG", r.case.name .. ": hydraulic mode / (sqrt 2 x Yang's f_h)",
               e.f / (math.sqrt(2) * hm.f_h), 1, 0.05)
      end
    end
  end
end)
