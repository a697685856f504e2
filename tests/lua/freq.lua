-- act:bode (issue 9, items 1, 7 and 8): the sine dwell of the EHA-SM example
-- at 2 % of its stroke, the result's fields, a Lua controller run serially,
-- and the messages bad input gets.  Run by tests/freq.t with the examples
-- beside it.
local eha = require "ehalab"
local test = require "ehalab.test"

local sm = require "frischemeier_eha_sm"
local act = sm.actuator

-- What to expect of the EHA-SM: a P law, U = K_DC (x_ref - x), through a
-- DC motor and a fixed pump is a first-order loop of K_v = 15 1/s (the
-- example sets its voltage gain so), H = 1/(1 + s/K_v): at 0.2 Hz
-- -0.03 dB and -4.8 deg, -3 dB at 15/(2 pi) = 2.39 Hz, -90 deg never from
-- the integrator alone (the motor and the 68 Hz hydraulic mode bring it at
-- 15 Hz).  The P law holds a static error only against friction and
-- leakage: a 1 kN Coulomb friction needs 0.2 MPa across the cylinder, about
-- 0.2 N m on the shaft with the pump's and motor's own friction, 0.9 A,
-- 0.07 V: 2 um of error at K_DC = 3.7e4 V/m, 1e-3 of the 2 mm amplitude,
-- 0.01 dB.  So the low-frequency gain is 0 dB within 0.2 dB.
local F = { 0.2, 0.5, 1, 2, 3, 5, 10, 20 }
local Kv = 15

test.procedure("act:bode on the EHA-SM at 2 % of the stroke", function(t)
  local b = act:bode { frequencies = F, amplitude = "2 %" }
  t:truth("BODE-KIND", "kind, amplitude (SI), operating point and load kept", b.kind == "position" and
          math.abs(b.amplitude - 0.002) < 1e-15 and b.around == 0 and b.load == 0, tostring(b.amplitude))
  local n = #F
  local ok = b.n == n
  for _, k in ipairs { "frequency", "gain", "gain_db", "phase", "thd", "explained", "steps", "settled", "measured",
                       "residual", "tries" } do
    ok = ok and type(b[k]) == "table" and #b[k] == n
  end
  t:truth("BODE-FIELDS", "every per-frequency field has n = " .. n .. " entries", ok)
  t:truth("BODE-SCALARS", "bandwidth, f_phase90, peak, wall_time, workers are numbers",
          type(b.bandwidth) == "number" and type(b.f_phase90) == "number" and type(b.peak) == "table" and
          type(b.peak.gain_db) == "number" and type(b.peak.frequency) == "number" and type(b.wall_time) == "number" and
          math.type(b.workers) == "integer" and b.workers >= 1)
  t:truth("BODE-NOFAIL", "no frequency failed", b.failed == nil)
  t:near("BODE-LF", "gain at 0.2 Hz (dB): the P loop holds no static error worth a tenth of a dB", b.gain_db[1], 0, 0.2)
  t:near("BODE-LF-PH", "phase at 0.2 Hz vs the first-order lag -atan(w/K_v) (deg)", b.phase[1],
         -math.deg(math.atan(2 * math.pi * 0.2 / Kv)), 1.0)
  local falls = true
  for k = 2, n do falls = falls and b.phase[k] < b.phase[k - 1] end
  t:truth("BODE-PHASE", "the phase falls monotonically", falls)
  t:within("BODE-BW", "-3 dB bandwidth near K_v/(2 pi) = 2.39 Hz (Hz)", b.bandwidth, 2.0, 2.8)
  t:within("BODE-P90", "-90 deg frequency: the motor and the hydraulic mode add lag (Hz)", b.f_phase90, 8, 20)
  t:truth("BODE-PEAK", "no resonance peak above the low-frequency gain (first-order loop)",
          b.peak.gain_db < 0.05, string.format("%.4f dB", b.peak.gain_db))
  local thd, expl = 0, 1
  for k = 1, 6 do thd = math.max(thd, b.thd[k]); expl = math.min(expl, b.explained[k]) end
  t:max("BODE-THD", "THD up to 5 Hz (friction is 1e-3 of the load)", thd, 0.01)
  t:min("BODE-EXPL", "explained share up to 5 Hz", expl, 0.999)
  print(string.format("EHA-SM at 2 %%: bandwidth %.3f Hz, -90 deg at %.2f Hz, %d workers, %.3f s",
                      b.bandwidth, b.f_phase90, b.workers, b.wall_time))
  for k = 1, n do
    print(string.format("  %5.2f Hz %8.3f dB %8.2f deg  THD %.2e  explained %.6f", F[k], b.gain_db[k], b.phase[k],
                        b.thd[k], b.explained[k]))
  end

  -- the same on one worker: bit for bit
  local s = act:bode { frequencies = { 1, 10 }, amplitude = "2 %", workers = 1 }
  local p = act:bode { frequencies = { 1, 10 }, amplitude = "2 %", workers = 2 }
  t:truth("BODE-PAR", "workers = 1 and workers = 2 agree bit for bit", s.workers == 1 and p.workers == 2 and
          s.gain[1] == p.gain[1] and s.gain[2] == p.gain[2] and s.phase[1] == p.phase[1] and s.phase[2] == p.phase[2])
  -- a log-spaced list
  local r = act:bode { frequencies = { from = "1 Hz", to = "4 Hz", n = 3 }, amplitude = "1 mm", around = "10 mm" }
  t:truth("BODE-RANGE", "{ from, to, n } gives n log-spaced frequencies", r.n == 3 and
          math.abs(r.frequency[2] - 2) < 1e-12 and r.frequency[3] == 4 and r.around == 0.01)
end)

test.procedure("act:bode, kind = \"stiffness\"", function(t)
  -- a 5 kN sine on 10 kN: the rod slips (break-away 1.5 kN); 1 kN would leave it stuck
  local b = act:bode { frequencies = { 1, 5 }, amplitude = "5 kN", load = "10 kN", kind = "stiffness" }
  t:truth("STIF-FIELDS", "stiffness = 1/gain (N/m) for each frequency", b.kind == "stiffness" and
          #b.stiffness == 2 and math.abs(b.stiffness[1] * b.gain[1] - 1) < 1e-12 and b.amplitude == 5000 and
          b.load == 10000)
  -- the hydraulic stiffness 2 beta A^2 / V of the two chambers at mid-stroke, V = 2e-5 + 5e-5 + A 0.05 m^3
  local A = sm.requirement.F_stall / 20.7e6
  local V = 2e-5 + 5e-5 + A * 0.05
  t:within("STIF-K", "dynamic stiffness at 5 Hz, of the order of the oil column's 2 beta A^2/V (N/m)",
           b.stiffness[2], 0.1 * 2 * 1.2e9 * A * A / V, 3 * 2 * 1.2e9 * A * A / V)
  local stuck = act:bode { frequencies = { 1 }, amplitude = "1 kN", load = "10 kN", kind = "stiffness" }
  t:truth("STIF-STUCK", "a force below the break-away leaves the rod stuck: the point fails and says why",
          stuck.failed ~= nil and stuck.failed[1].message:find("does not move", 1, true) ~= nil and
          stuck.gain[1] ~= stuck.gain[1], stuck.failed and stuck.failed[1].message)
end)

test.procedure("act:bode with a Lua controller runs on one worker", function(t)
  local s = act:spec()
  local calls = 0
  s.control = eha.control.lua { sample_rate = "4 kHz", voltage_gain = s.control.voltage_gain,
                                law = function(_, m) calls = calls + 1; return m.x_ref - m.x end }
  local lact = eha.actuator(s)
  local b = lact:bode { frequencies = { 1, 3 }, amplitude = "2 %" }
  local ref = act:bode { frequencies = { 1, 3 }, amplitude = "2 %" }
  t:truth("LUA-SERIAL", "workers = 1 and the law was called", b.workers == 1 and calls > 1000, calls)
  -- the sampled law adds half a sample of delay: 360 f / 8 kHz = 0.14 deg at 3 Hz
  t:near("LUA-GAIN", "gain at 3 Hz vs the built-in P law (dB)", b.gain_db[2], ref.gain_db[2], 0.05)
  t:near("LUA-PHASE", "phase at 3 Hz vs the built-in P law (deg)", b.phase[2], ref.phase[2], 0.5)
end)

-- each bad input raises a message that names the value and the range, at this file's line
local function refused(t, id, what, opts, fragment)
  local ok, msg = pcall(function() return act:bode(opts) end)
  t:truth(id, what, not ok and msg:find("freq.lua:%d+: bode: ") ~= nil and msg:find(fragment, 1, true) ~= nil,
          tostring(msg))
end

test.procedure("act:bode refuses bad input", function(t)
  refused(t, "BAD-AMP-STROKE", "an amplitude larger than the stroke", { frequencies = { 1 }, amplitude = "120 mm" },
          "'amplitude' = 120 mm is larger than the stroke (100 mm)")
  refused(t, "BAD-AMP-ROOM", "an amplitude beyond the room to the end stop",
          { frequencies = { 1 }, amplitude = "10 mm", around = "45 mm" },
          "'amplitude' = 10 mm around 45 mm leaves the stroke [-50, 50] mm: at most 5 mm here")
  refused(t, "BAD-AROUND", "an operating point outside the stroke", { frequencies = { 1 }, amplitude = "2 %", around = "60 mm" },
          "'around' = 60 mm is outside the stroke [-50, 50] mm")
  refused(t, "BAD-EMPTY", "an empty frequency list", { frequencies = {}, amplitude = "2 %" },
          "the frequency list is empty")
  refused(t, "BAD-ORDER", "a list that does not increase", { frequencies = { 1, 3, 2 }, amplitude = "2 %" },
          "the frequencies must increase: frequency 3 = 2 Hz follows 3 Hz")
  refused(t, "BAD-ZERO", "a frequency <= 0", { frequencies = { 0, 1 }, amplitude = "2 %" },
          "frequency 1 = 0 Hz must be > 0 Hz")
  refused(t, "BAD-DT", "a frequency the fixed output interval cannot resolve",
          { frequencies = { 1, 20 }, amplitude = "2 %", dt = "10 ms" },
          "frequency 20 Hz is above what the output interval dt = 0.01 s resolves: at most 1/(8 dt) = 12.5 Hz")
  refused(t, "BAD-N", "from/to with n < 2", { frequencies = { from = "1 Hz", to = "10 Hz", n = 1 }, amplitude = "2 %" },
          "frequencies.n = 1 is out of range (accepted: 2 .. 4096)")
  refused(t, "BAD-UNIT", "a frequency that is not one", { frequencies = { 1, "2 mm" }, amplitude = "2 %" },
          "frequency 2: '2 mm' is not a frequency")
  refused(t, "BAD-AMP-DIM", "a force amplitude for a position Bode", { frequencies = { 1 }, amplitude = "2 kN" },
          "'2 kN' is a force (N), expected a length (m)")
  refused(t, "BAD-AMP-MISSING", "no amplitude", { frequencies = { 1 } }, "'amplitude' is required")
  refused(t, "BAD-KIND", "an unknown kind", { frequencies = { 1 }, amplitude = "2 %", kind = "speed" },
          "'kind' must be \"position\"")
  refused(t, "BAD-OPTION", "an unknown option", { frequencies = { 1 }, amplitude = "2 %", settel = 2 },
          "unknown option 'settel' (did you mean 'settle'?)")
  refused(t, "BAD-MEASURE", "no measured period", { frequencies = { 1 }, amplitude = "2 %", measure = 0 },
          "'measure' = 0 must be a whole number of periods, 1 .. 10000")
  refused(t, "BAD-LOAD", "a load the actuator cannot hold", { frequencies = { 1 }, amplitude = "2 %", load = "2 MN" },
          "no equilibrium under the initial load")
end)
