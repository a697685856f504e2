-- Test procedure for the 20 kN EHA of the EHA study (examples/eha_study_20kN.lua):
-- the paper's three position steps, small, medium and the 0.05 m maximum, each
-- simulated for 10 s (section 4, Figs 5-6), against the design requirement of
-- section 3: settle within 1 s.
--
--   ehalab test examples/eha_study_20kN_steps.lua        TAP, exit 0 when all hold
--   ehalab --out out run examples/eha_study_20kN_steps.lua   report, CSV and plots in out/
--
-- The paper does not state the small and medium step sizes; 10 mm and 25 mm
-- are 20 % and 50 % of the 50 mm half-stroke, between the 5-25 % small-signal
-- steps of ARP practice (Frischemeier, section 2) and the maximum.
local eha = require "ehalab"
local test = require "ehalab.test"
local act = require "eha_study_20kN"

local steps = {
  { name = "small", to = "10 mm" },
  { name = "medium", to = "25 mm" },
  { name = "maximum", to = "50 mm" },
}

test.procedure("EHA study: three position steps, 10 s each", function(t)
  local metrics, power = {}, {}
  for i, s in ipairs(steps) do
    local r, msg = act:step { to = s.to, duration = "10 s" }
    t:truth(string.format("EHA-RUN-%02d", i), s.name .. " step simulated to 10 s", r ~= nil, msg)
    if not r then return end
    local m = r.metrics
    -- section 3: "a settling time of 1 second for a maximum step of 0.05 m",
    -- the design rule of De Negri et al. it cites: read as MATLAB's
    -- stepinfo reads it, the 2 % band about the value the response settles to
    t:max(string.format("EHA-DYN-%02d", i), string.format("settling time (2 %%), %s step", s.to),
          m.stepinfo.settling_time, "1 s")
    -- and against the command: by the end of the run the rod is within 2 %
    -- of it (the P law's spring-load error creeps in slowly; the time it
    -- takes is in the table, "settling to command")
    t:truth(string.format("EHA-DYN-%02d-CMD", i), string.format("within 2 %% of the command at 10 s, %s step", s.to),
            m.settled, string.format("error %s", eha.format(m.steady_state_error, "mm")))
    -- DESIGN.md: input = output + losses + change of stored energy, within 0.5 %
    t:max(string.format("EHA-PWR-%02d", i), string.format("energy balance residual, %s step", s.to),
          math.abs(r.balance.relative), 0.005)
    metrics[#metrics + 1] = {
      s.to, eha.format(m.rise_time, "s"), eha.format(m.stepinfo.settling_time, "s"), eha.format(m.settling_time, "s"),
      string.format("%.2f %%", m.overshoot), eha.format(m.peak, "mm"), eha.format(m.peak_time, "s"),
      eha.format(m.steady_state_error, "mm"),
    }
    local p_in, t_in = r:max("P_shaft")
    local p_out, t_out = r:max("P_load")
    power[#power + 1] = {
      s.to, string.format("%.1f W at %.2f s", p_in, t_in), string.format("%.1f W at %.2f s", p_out, t_out),
      string.format("%.1f J", r.energy.shaft), string.format("%.1f J", r.energy.load),
      string.format("%.1f W", r:mean("P_shaft", 5, 10)), string.format("%.2g %%", 100 * r.balance.relative),
    }
    -- the series and the figure of each step: position and power (Figs 5 and 6)
    local tag = s.to:gsub(" ", "")
    r:write_csv("eha_study_20kN_step_" .. tag .. ".csv")
    local fig, why = r:plot {
      title = "EHA study, " .. s.to .. " step",
      output = "eha_study_20kN_step_" .. tag .. ".png",
      panels = {
        { "x_ref", "x", ylabel = "position [mm]", scale = 1000 },
        { "P_shaft", "P_pump_hydraulic", "P_load", ylabel = "power [W]" },
      },
    }
    if not fig then t:note("no plot: " .. why) end
  end
  local report = table.concat({
    "EHA study, 20 kN FPVS actuator: three position steps, 10 s each",
    "",
    "step metrics against the command (settling 2 % also as MATLAB stepinfo reads it, about the final value):",
    eha.text_table {
      header = { "step", "rise 10-90 %", "settling 2 %", "settling to command", "overshoot", "peak", "peak time", "ss error" },
      rows = metrics },
    "",
    "power and energy over 10 s (shaft = pump input T*w, load = rod output F*v):",
    eha.text_table {
      header = { "step", "peak shaft power", "peak output power", "shaft energy", "output energy",
                 "holding power 5-10 s", "balance residual" },
      rows = power },
  }, "\n")
  t:note(report)
  -- the report beside the CSV and the figures (below --out DIR)
  assert(eha.write_text("eha_study_20kN_report.txt", report .. "\n"))
end)
