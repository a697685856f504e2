-- Yang et al. 2024 (CVA vs EHA): the results its authors released for test
-- condition (a) of each series, to calibrate ehalab's models of the two
-- prototypes (examples/yang2024_cva.lua, examples/yang2024_eha.lua) the way
-- an engineer calibrates on one rig test.  Plain data, SI units, the unit in
-- every key name (_W watts, _s seconds, _m metres, _N newtons, _Hz hertz,
-- _pct per cent).  Each value cites the table of the paper it comes from.
-- How ehalab reads the paper: doc/papers.md, section "Calibration data".
--
--   local m = require "yang2024_measured"
--   m.load_spectrum.a.eha.model.output_W        --> 592.3
--
-- Conditions (b)-(e) are withheld on purpose and must never be added here,
-- nor anywhere else in the project: they are the blind test of the
-- calibrated models, predicted from them and compared only afterwards.
--
-- Data only: `ehalab test` on this file alone has nothing to check (said
-- here, so that it skips instead of failing; it does not count when the
-- file is required by another).
require("ehalab.test").nothing_to_test("a data module: the measured results, checked by the scripts that use them")
return {
  source = "Yang B., Lu Y., Jiang H., Ling Z., Li T., Liu H., Ouyang X.: Quantitative Comparative Study " ..
           "on the Performance of a Valve-Controlled Actuator and Electro-Hydrostatic Actuator. " ..
           "Actuators 2024, 13(4), 118, doi:10.3390/act13040118. Condition (a) of its Tables 6, 7, 8, 9, " ..
           "13, 14, 16 and 17, released for calibration.",
  withheld = "Conditions (b)-(e) of the load-spectrum and velocity-step series are withheld, as are the " ..
             "paper's Tables 15, 18 and 19: they are the blind test. Never add them here or tune to them.",

  -- Load spectrum (a), Table 3 with the force amplitude read x 10 (5 kN is
  -- printed; the output powers below are only consistent with 50 kN):
  -- x = 37.5 mm sin(2 pi 0.1 t), the force 90 degrees ahead (in phase with
  -- the velocity).  Powers are means over two periods after start-up;
  -- efficiency = output / input.
  load_spectrum = {
    a = {
      frequency_Hz = 0.1,                   -- Table 3 (a)
      displacement_amplitude_m = 37.5e-3,   -- Table 3 (a)
      force_amplitude_N = 50e3,             -- Table 3 (a): printed 5 kN, read x 10 (doc/papers.md)
      force_lead_deg = 90,                  -- section 3.2: the force leads the displacement by 90 degrees
      periods_averaged = 2,                 -- Tables 6, 7, 13, 14: "in the two load spectrum periods"
      cva = {
        model = {
          pipeline_loss_W = 61.3,           -- Table 6 (a): loss along the pipelines (eq. 10)
          valve_throttling_loss_W = 987.9,  -- Table 6 (a): throttling loss of the servo valve (eq. 12)
          cylinder_leakage_loss_W = 25.0,   -- Table 6 (a): leakage loss in the cylinder (eq. 14)
          output_W = 589.1,                 -- Table 6 (a)
          efficiency_pct = 35.4,            -- Table 6 (a)
          -- not printed: output + the three losses (the paper's efficiency is output / that sum)
          input_W = 1663.3,                 -- Table 6 (a): 589.1 + 61.3 + 987.9 + 25.0
        },
        prototype = {
          input_W = 1584.0,                 -- Table 13 (a): hydraulic power at the servo valve inlet
          output_W = 597.4,                 -- Table 13 (a)
          efficiency_pct = 37.7,            -- Table 13 (a)
          input_measured_at = "hydraulic power at the servo valve inlet",
        },
      },
      eha = {
        model = {
          cylinder_leakage_loss_W = 27.6,   -- Table 7 (a): leakage loss in the cylinder
          motor_loss_W = 233.6,             -- Table 7 (a): copper + iron + driver (eqs 29-35)
          pump_loss_W = 117.7,              -- Table 7 (a): gear pump leakage + viscous friction (eqs 21-28)
          output_W = 592.3,                 -- Table 7 (a)
          efficiency_pct = 61.0,            -- Table 7 (a)
          -- not printed: output + the three losses (the paper's efficiency is output / that sum)
          input_W = 971.2,                  -- Table 7 (a): 592.3 + 27.6 + 233.6 + 117.7
        },
        prototype = {
          input_W = 1064.3,                 -- Table 14 (a): electrical power into the driver
          output_W = 629.1,                 -- Table 14 (a)
          efficiency_pct = 59.1,            -- Table 14 (a)
          input_measured_at = "electrical power into the motor driver",
        },
      },
    },
  },

  -- Velocity step (a), Table 4: 0 -> 20 mm/s against 50 kN, open loop.  The
  -- paper calls the figure the rise (or fall) time of the piston velocity
  -- and does not define it further; the usual reading is 10 % -> 90 % of
  -- the velocity change.
  velocity_step = {
    a = {
      initial_velocity_m_per_s = 0,         -- Table 4 (a)
      terminal_velocity_m_per_s = 20e-3,    -- Table 4 (a)
      load_N = 50e3,                        -- Table 4 (a)
      response_time_definition = "rise time of the piston velocity, not defined further in the paper " ..
                                 "(usual reading: 10 % to 90 % of the velocity change)",
      cva = {
        model_response_s = 0.021,           -- Table 8 (a): CVA model, 21 ms
        prototype_response_s = 0.023,       -- Table 16 (a): CVA prototype, 23 ms
      },
      eha = {
        model_response_s = 0.075,           -- Table 9 (a): EHA model, 75 ms
        prototype_response_s = 0.082,       -- Table 17 (a): EHA prototype, 82 ms
      },
    },
  },
}
