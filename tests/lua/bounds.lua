-- Bode requirement bounds (issue 9, item 4) on a Bode written out here, so
-- the margins are known by hand: tests/bounds.t checks each verdict and
-- what a failure says.
local test = require "ehalab.test"

-- gain_db and phase of a made-up actuator at five frequencies
local bode = { frequency = { 1, 2, 4, 8, 16 }, gain_db = { 0, -0.5, -2, -10, -25 },
               phase = { -10, -20, -45, -90, -150 } }

test.procedure("bode bounds", function(t)
  -- -12 dB/decade from 4 Hz: the bound is -3.61 dB at 8 Hz, -7.22 dB at 16 Hz; the tightest point is 1 Hz (0 dB)
  t:bode_upper("B-UP-PASS", "upper bound, -12 dB/decade from 4 Hz", bode, { corner = "4 Hz", slope = -12 })
  -- -20 dB/decade from 2 Hz: -6.02 dB at 4 Hz, where the gain is -2 dB: fails there
  t:bode_upper("B-UP-FAIL", "upper bound, -20 dB/decade from 2 Hz", bode, { corner = "2 Hz", slope = -20 })
  -- a lower bound -1 dB at 1 Hz, -3 dB at 4 Hz, -12 dB at 8 Hz: the gain clears it everywhere
  t:bode_lower("B-LO-PASS", "lower bound", bode, { points = { { 1, -1 }, { 4, -3 }, { 8, -12 } }, class = "medium" })
  -- -1 dB up to 8 Hz: -10 dB at 8 Hz fails
  t:bode_lower("B-LO-FAIL", "lower bound, too high", bode, { points = { { "1 Hz", -1 }, { "8 Hz", -1 } } })
  -- phase bound -30 deg at 1 Hz to -100 deg at 8 Hz: at 4 Hz the bound is -30 - 70*2/3 = -76.7 deg
  t:bode_phase("B-PH-PASS", "phase lag bound", bode, { points = { { 1, -30 }, { 8, -100 } } })
  t:bode_phase("B-PH-FAIL", "phase lag bound, too tight", bode, { points = { { 1, -5 }, { 16, -100 } } })
  t:truth("B-CLASS", "amplitude classes: 1 % small, 2 % medium, 10 % large",
          test.amplitude_class(0.01) == "small" and test.amplitude_class(0.02) == "medium" and
          test.amplitude_class(0.1) == "large")
  local ok, msg = pcall(t.bode_upper, t, "B-BAD", "rad/s is refused", bode, { corner = "25 rad/s", slope = -12 })
  t:truth("B-HZ", "a bound's frequency in rad/s is refused", not ok and msg:find("in Hz", 1, true) ~= nil, msg)
end)
