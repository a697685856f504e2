-- The calibrated parameters of the Yang 2024 prototypes, written by
-- examples/yang2024_calibration.lua from condition (a) only (the released
-- data, examples/yang2024_measured.lua).  SI units.  Do not edit by hand:
-- `make calibrate` makes it again.
return {
  eha = {   -- neldermead, MAXEVAL_REACHED after 80 evaluations, cost 6.166 (start 663.7)
    ["pump.gap_axial"] = 2.21253047e-05,   -- sigma 4.58e-07: determined by (a)
    ["motor.switch_energy"] = 0.00261543259,   -- sigma 0.00016: determined by (a)
    ["motor.speed_bandwidth"] = 19.8909358,   -- sigma 1.16: determined by (a)
  },
  cva = {   -- cobyla, MAXEVAL_REACHED after 80 evaluations, cost 10.42 (start 173.4)
    ["valve.leak_flow"] = 1.66666667e-07,   -- sigma 8.4e-07: determined by (a)
    ["valve.time_constant"] = 0.0112641531,   -- sigma 0.00128: determined by (a)
    ["pressure_line.filter_dp"] = 889150.129,   -- sigma 1.5e+06: poorly determined by (a)
  },
  -- condition (a) with these values, as the calibration computed it
  results = {
    eha = { cylinder_loss = 3.57864798, efficiency_pct = 61.0218893, friction = 5.07169656, input = 968.14348, motor_loss = 251.275498, output = 590.779443, pump_loss = 117.441908, response_s = 0.0803031571 },
    cva = { cylinder_loss = 3.58534539, efficiency_pct = 37.1559804, friction = 5.62650654, input = 1601.2278, output = 590.780527, pipeline_loss = 12.5895179, response_s = 0.0232861857, throttling = 985.758629, valve_inlet = 1590.00118, valve_leak = 8.07610117 },
  },
}
