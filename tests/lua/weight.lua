-- ehalab.weight (issue 11 item 7): Frischemeier's weight and envelope
-- estimates (section 4, tables 1 and 2) for the two designs of
-- examples/frischemeier_sizing.lua with the illustrative coefficient set of
-- examples/frischemeier_weight_example.lua, against hand calculations from
-- those coefficients; the illustrative label carried through; the envelope
-- rules binding in turn and the limits that cannot be met reported; bad
-- coefficients and options refused naming the value.  Run by tests/weight.t.
--
-- The hand values: A = 102 kN / 20.7 MPa = 49.275 cm^2, d_Z = sqrt(4 A / pi)
-- = 79.208 mm, stroke 0.1 m (frischemeier_sizing.lua); V_g and the motor
-- ratings are the designs' own (tests/design.t checks them against the
-- paper's hand rating); every other number is the example's coefficient.
local test = require "ehalab.test"
local weight = require "ehalab.weight"

-- the example's designs, without registering its own procedure (its
-- simulations are tests/examples.t's)
local register = test.procedure
test.procedure = function() end
local designs = require("frischemeier_sizing").designs
test.procedure = register
local coefs = require "frischemeier_weight_example"

local PI = math.pi
local A, STROKE = 102e3 / 20.7e6, 0.1
local OPTS = { valves = 6, piping = "10 mm", accumulator = { surface = "0.2 m^2", volume = "1 L", body_volume = "1.5 L" } }

local function copy(t)
  if type(t) ~= "table" then return t end
  local c = {}
  for k, v in pairs(t) do c[k] = copy(v) end
  return c
end

local function with(base, f) local c = copy(base); f(c); return c end

-- the motor's and the accumulator's body at l/d = r: d = cbrt(4 V / (pi r)), l = r d
local function body(V, r) local d = (4 * V / (PI * r)) ^ (1 / 3); return d, r * d end
-- the l/d that gives the body the length l
local function ld_for(V, l) return (l / (4 * V / PI) ^ (1 / 3)) ^ 1.5 end

-- the hand estimate of the fixed parts (example coefficients, SI)
local function fixed(d)
  local Vg_rev = d.displacement * 2 * PI * 1e6                 -- cm^3/rev
  local dZ = math.sqrt(4 * A / PI)
  local h = 0.010 + 1.15 * dZ
  local lP = 2 / 3 * 0.090 * (1 + 1.8 * Vg_rev) ^ (1 / 3)      -- k1 = 1.8 rev/cm^3
  return { V_H = A * STROKE, m_cyl = 12 + 60e3 * A * STROKE + 2.5 * 6, m_pump = 1.2 + 0.5 * Vg_rev,
           dZ = dZ, h = h, b = 0.025 + 1.2 * dZ ^ 2 / h, l = 0.150 + 1.0 * STROKE,
           lP = lP, dP = 2 / math.sqrt(PI) * lP / 1.3, m_acc = 1 + 12 * 0.2 + 1200 * 1e-3 }
end

test.procedure("weight: the EHA-SM against the hand calculation", function(t)
  local d = designs[1].design
  local est = weight.estimate(d, coefs, OPTS)
  local c, e, h = est.components, est.envelope, fixed(d)
  -- the label
  t:truth("WT-LABEL", "the illustrative mark is carried into the result", est.illustrative == true and
          est.label:find("illustrative coefficients, not data", 1, true) ~= nil, tostring(est.label))
  t:truth("WT-LABEL-SHEET", "... into the sheet's first row", est.sheet[1][2] == "ILLUSTRATIVE" and est.sheet[1][4] == est.label)
  t:truth("WT-LABEL-TEXT", "... and heads the text", est:text():find("^ILLUSTRATIVE: illustrative coefficients, not data") ~= nil)
  -- table 1
  t:near("WT-SM-CYL", "cylinder: 12 kg + 60 kg/L x 0.49275 L + 2.5 kg x 6 = 56.565 kg", c.cylinder.mass, 56.5652, 1e-4)
  t:near("WT-SM-CYL-F", "cylinder: the form at V_H = A_Z stroke (kg)", c.cylinder.mass, h.m_cyl, 1e-12)
  t:near("WT-SM-VH", "V_H = A_Z (x_max - x_min) (m^3)", c.cylinder.stroke_volume, h.V_H, 1e-18)
  t:near("WT-SM-PUMP", "pump: 1.2 kg + 0.5 kg/(cm^3/rev) x 2.7457 cm^3/rev = 2.573 kg", c.pump.mass, 2.5729, 1e-4)
  t:near("WT-SM-PUMP-F", "pump: the form at the design's V_g (kg)", c.pump.mass, h.m_pump, 1e-12)
  -- the DC motor: P_cont / n_max = M_cont, 4.3234 N m; 1.25 x 4.3234^0.9 = 4.668 kg
  t:near("WT-SM-MNOM", "M_nom = P_cont / n_max = the continuous rating M_cont (N m)", c.motor.torque, d.rating.M_cont, 1e-12)
  t:near("WT-SM-MOT", "DC motor: 1.25 (4.3234 N m)^0.9 = 4.668 kg", c.motor.mass, 4.6683, 1e-4)
  t:near("WT-SM-MOT-F", "DC motor: the form (kg)", c.motor.mass, 1.25 * d.rating.M_cont ^ 0.9, 1e-12)
  t:near("WT-SM-KGKW", "the motor is about 1 kg/kW of its continuous power (kg/kW)", c.motor.mass / (c.motor.power * 1e-3), 1.03, 0.01)
  t:near("WT-SM-ACC", "accumulator: 1 kg + 12 kg/m^2 x 0.2 m^2 + 1200 kg/m^3 x 1 L = 4.6 kg", c.accumulator.mass, 4.6, 1e-12)
  t:near("WT-SM-PE", "electronics: 2.5 kg + 1.2 kg/kW x P_cont (kg)", c.electronics.mass, 2.5 + 1.2e-3 * d.rating.P_cont, 1e-12)
  local total = h.m_cyl + h.m_pump + 1.25 * d.rating.M_cont ^ 0.9 + h.m_acc + 2.5 + 1.2e-3 * d.rating.P_cont
  t:near("WT-SM-TOTAL", "total: the five parts, 76.34 kg (the 80 kg class)", est.total_mass, total, 1e-9)
  t:within("WT-SM-CLASS", "an 80 kg-class EHA (kg)", est.total_mass, 70, 90)
  -- table 2
  t:near("WT-SM-DZ", "d_Z = sqrt(4 A / pi) = 79.208 mm (m)", c.cylinder.d, 0.079208, 1e-6)
  t:near("WT-SM-H", "h_Zyl = 10 mm + 1.15 d_Z (m)", c.cylinder.h, h.h, 1e-15)
  t:near("WT-SM-B", "b_Zyl = 25 mm + 1.2 d_Z^2 / h_Zyl (m)", c.cylinder.b, h.b, 1e-15)
  t:near("WT-SM-L", "l_Zyl = 150 mm + 1.0 x 100 mm (m)", c.cylinder.l, 0.25, 1e-15)
  t:near("WT-SM-LP", "l_P = (2/3) 90 mm cbrt(1 + 1.8 x 2.7457) = 108.68 mm (m)", c.pump.l, 0.10868, 1e-5)
  t:near("WT-SM-LP-F", "l_P: the form (m)", c.pump.l, h.lP, 1e-14)
  t:near("WT-SM-DP", "d_P = (2 / sqrt pi) l_P / 1.3 (m)", c.pump.d, h.dP, 1e-14)
  local V = 2.0e-4 * d.rating.M_cont ^ 0.9
  t:near("WT-SM-VMOT", "V_mot = 2e-4 m^3 x (4.3234 N m)^0.9 = 0.747 L (m^3)", c.motor.volume, V, 1e-15)
  -- no limits: rule 1, the motor fills l_Zyl - l_P
  local r = ld_for(V, 0.25 - h.lP)
  t:truth("WT-SM-RULE1", "rule 1 sets the motor's l/d: " .. c.motor.binding_rule, c.motor.binding_rule == "l_Zyl")
  t:near("WT-SM-LD", "the motor's l/d makes the line l_Zyl: 1.7227", c.motor.ld, r, 1e-9)
  t:near("WT-SM-LMOT", "l_mot = l_Zyl - l_P (m)", c.motor.l, 0.25 - h.lP, 1e-12)
  local dm = body(V, r)
  t:near("WT-SM-DMOT", "d_mot = cbrt(4 V / (pi l/d)) = 82.03 mm (m)", c.motor.d, dm, 1e-12)
  local ra = ld_for(1.5e-3, 0.25)
  local da = body(1.5e-3, ra)
  t:near("WT-SM-ACC-LD", "the accumulator's 1.5 L body fills l_Zyl: l/d 2.860", c.accumulator.ld, ra, 1e-9)
  t:near("WT-SM-ACC-D", "d_Acc (m)", c.accumulator.d, da, 1e-12)
  -- the envelope: the cylinder (101.1 mm) the tallest, plus 10 mm piping; width side by side
  t:truth("WT-SM-TALL", "the cylinder is the tallest: " .. e.tallest, e.tallest == "cylinder")
  t:near("WT-SM-HEIGHT", "height = h_Zyl + 10 mm piping (m)", e.height, h.h + 0.010, 1e-12)
  t:near("WT-SM-LENGTH", "length = l_Zyl (m)", e.length, 0.25, 1e-12)
  t:near("WT-SM-WIDTH", "width = max(d_mot, d_P) + b_Zyl + d_Acc (m)", e.width, math.max(dm, h.dP) + h.b + da, 1e-12)
  t:truth("WT-SM-MET", "no limit given, nothing violated", e.met and #e.violations == 0 and e.binding_rule == "l_Zyl")
  -- the power electronics' cuboid closes its surface
  local pe = c.electronics
  t:near("WT-SM-PE-A", "electronics: 2 (l b + l h + b h) = A_PWM = 0.05/(15 x 40) m^2/W x P_cont (m^2)",
         2 * (pe.l * pe.b + (pe.l + pe.b) * pe.h), 0.05 / 600 * d.rating.P_cont, 1e-12)
  t:near("WT-SM-PE-LB", "electronics: l / b = 1.5", pe.l / pe.b, 1.5, 1e-12)
end)

test.procedure("weight: the EHA-SP against the hand calculation", function(t)
  local d = designs[2].design
  local est = weight.estimate(d, coefs, OPTS)
  local c, h = est.components, fixed(d)
  -- the induction motor's rating: the design load M_90 = 0.9 M_k at n_90, over n_syn = 400 Hz / 2
  local n_syn = 2 * PI * 400 / 2
  local s90 = 0.25 * 0.9 / (1 + math.sqrt(0.19))
  local M_nom = 0.9 * d.rating.M_k * (1 - s90)
  t:near("WT-SP-MNOM", "M_nom = 0.9 M_k n_90 / n_syn = 0.9 x 5.108 x (1 - s_90) = 3.877 N m", c.motor.torque, M_nom, 1e-9)
  t:near("WT-SP-MNOM-V", "... 3.877 N m", c.motor.torque, 3.877, 1e-3)
  t:near("WT-SP-SPEED", "n_mot,max = n_syn (rad/s)", c.motor.speed, n_syn, 1e-9)
  t:near("WT-SP-MOT", "AC motor: 1.25 M_nom^0.9 (kg)", c.motor.mass, 1.25 * M_nom ^ 0.9, 1e-9)
  t:near("WT-SP-PUMP", "pump at the servopump's V_g = 2.686 cm^3/rev (kg)", c.pump.mass, 1.2 + 0.5 * 2.6861, 1e-4)
  t:truth("WT-SP-NOPE", "the EHA-SP has no power electronics", c.electronics == nil)
  t:near("WT-SP-TOTAL", "total: cylinder, pump, motor, accumulator (kg)", est.total_mass,
         h.m_cyl + h.m_pump + 1.25 * M_nom ^ 0.9 + h.m_acc, 1e-9)
  t:truth("WT-SP-LABEL", "the mark again", est.illustrative and est.label:find("not data", 1, true) ~= nil)
  -- the masses only, without the accumulator
  local m = weight.estimate(d, coefs, { valves = 6, envelope = false })
  t:truth("WT-SP-NOENV", "envelope = false: no envelope, no accumulator", m.envelope == nil and m.components.accumulator == nil)
  t:near("WT-SP-NOENV-M", "... the three parts (kg)", m.total_mass, h.m_cyl + h.m_pump + 1.25 * M_nom ^ 0.9, 1e-9)
end)

test.procedure("weight: the envelope rules bind in turn, the limits not met reported", function(t)
  local d = designs[1].design
  local h = fixed(d)
  local V = 2.0e-4 * d.rating.M_cont ^ 0.9
  local function est(extra)
    local o = copy(OPTS)
    for k, v in pairs(extra) do o[k] = v end
    return weight.estimate(d, coefs, o)
  end
  local function find(e, rule, part)
    for _, v in ipairs(e.violations) do if v.rule == rule and v.part == part then return v end end
  end
  -- rule 2: h_lim = 80 mm, below the 82 mm of the motor that rule 1 gives
  local e2 = est { h_lim = "80 mm", piping = 0 }
  local m2 = e2.components.motor
  t:truth("WT-R2", "h_lim = 80 mm: rule 2 sets the motor's l/d: " .. m2.binding_rule, m2.binding_rule == "h_lim")
  t:near("WT-R2-D", "... d_mot = h_lim (m)", m2.d, 0.080, 1e-12)
  t:near("WT-R2-LD", "... l/d = 4 V / (pi h_lim^3)", m2.ld, 4 * V / (PI * 0.08 ^ 3), 1e-9)
  local v1 = find(e2.envelope, "l_Zyl", "motor")
  local line = h.lP + 0.08 * 4 * V / (PI * 0.08 ^ 3)
  t:near("WT-R2-R1", "... rule 1 reported: the line beyond l_Zyl by (m)", v1 and v1.excess or 0 / 0, line - 0.25, 1e-12)
  local vc = find(e2.envelope, "h_lim", "cylinder")
  t:near("WT-R2-CYL", "... the cylinder (fixed) above h_lim by (m)", vc and vc.excess or 0 / 0, h.h - 0.08, 1e-12)
  t:truth("WT-R2-TEXT", "... said in words: " .. (vc and vc.text or "none"),
          vc and vc.text:find("rule 2 (the largest allowable height h_lim) not met: the cylinder's height 101.1 mm exceeds "
                                .. "h_lim = 80 mm by 21.09 mm", 1, true) ~= nil)
  -- rule 3: h_lim = 70 mm needs l/d 2.77 > 2.5, the line 290 mm > l_lim = 270 mm: l_lim wins, the motor fatter
  local e3 = est { h_lim = "70 mm", l_lim = "270 mm" }
  local m3 = e3.components.motor
  t:truth("WT-R3", "l_lim = 270 mm: rule 3 sets the motor's l/d: " .. m3.binding_rule, m3.binding_rule == "l_lim"
          and e3.envelope.binding_rule == "l_lim")
  t:near("WT-R3-LD", "... the line is l_lim: l/d", m3.ld, ld_for(V, 0.27 - h.lP), 1e-9)
  local vm = find(e3.envelope, "h_lim", "motor")
  t:near("WT-R3-H", "... rule 2 reported on the motor (m)", vm and vm.excess or 0 / 0, body(V, m3.ld) - 0.07, 1e-12)
  t:truth("WT-R3-MET", "... the length is met", find(e3.envelope, "l_lim", "motor") == nil and not e3.envelope.met)
  -- h_lim that nothing can meet: 60 mm, the motor at the range's end (l/d 2.5), every part above it
  local e4 = est { h_lim = "60 mm" }
  local m4 = e4.components.motor
  t:truth("WT-H-RANGE", "h_lim = 60 mm: the motor at its l/d range's end: " .. m4.binding_rule .. string.format(" (%.3g)", m4.ld),
          m4.binding_rule == "ld_max" and m4.ld == 2.5)
  local vh = find(e4.envelope, "h_lim", "motor")
  t:near("WT-H-MOTOR", "... reported, not a crash: d_mot above h_lim by (m)", vh and vh.excess or 0 / 0, body(V, 2.5) - 0.06, 1e-12)
  local parts = {}
  for _, v in ipairs(e4.envelope.violations) do if v.rule == "h_lim" then parts[#parts + 1] = v.part end end
  t:truth("WT-H-ALL", "... every part above 60 mm reported: " .. table.concat(parts, ", "), #parts == 4)
  local rows = 0
  for _, r in ipairs(e4.sheet) do if tostring(r[1]):find("^not met: h_lim") then rows = rows + 1 end end
  t:truth("WT-H-SHEET", "... and on the sheet (" .. rows .. " rows)", rows == 4)
end)

-- the message of an estimate that must fail
local function refused(c, o, dd)
  local ok, msg = pcall(function() local e = weight.estimate(dd or designs[1].design, c, o or OPTS); return e end)
  return not ok and tostring(msg) or "(accepted)"
end

test.procedure("weight: bad coefficients and options", function(t)
  local cases = {
    { "WT-BAD-MISSING", "a missing coefficient", "weight: pump: coefficient k1 is missing (m = k0 + k1 V_g)",
      with(coefs, function(c) c.pump.mass.k1 = nil end) },
    { "WT-BAD-MISSING-SIZE", "a missing size coefficient", "weight: pump: size coefficient lambda is missing (l_P = (2/3) k0",
      with(coefs, function(c) c.pump.size.lambda = nil end) },
    { "WT-BAD-PART", "a missing part", "weight: motor: coefficients.motor is missing (m = k0 (P_mot,cont / n_mot,max)^k1)",
      with(coefs, function(c) c.motor = nil end) },
    { "WT-BAD-LD", "an l/d range upside down", "weight: motor: the l/d range ld = { 2.5, 0.8 } must have 0 < min <= max",
      with(coefs, function(c) c.motor.size.ld = { 2.5, 0.8 } end) },
    { "WT-BAD-LD-SHAPE", "an l/d that is no range", "weight: accumulator: size coefficient ld must be the l/d range { min, max }",
      with(coefs, function(c) c.accumulator.size.ld = 2 end) },
    { "WT-BAD-NEG", "a negative power-law factor", "weight: motor: coefficient k0 = -1.25 must be > 0 and finite",
      with(coefs, function(c) c.motor.mass.k0 = -1.25 end) },
    { "WT-BAD-NEG-SLOPE", "a negative slope", "weight: cylinder: coefficient k1 = -60000 must be >= 0 and finite",
      with(coefs, function(c) c.cylinder.mass.k1 = "-60 kg/L" end) },
    { "WT-BAD-UNIT", "a coefficient in the wrong dimension", "weight: cylinder: coefficient k1: '60 kg/m' is",
      with(coefs, function(c) c.cylinder.mass.k1 = "60 kg/m" end) },
    { "WT-BAD-STRING", "a dimensionless coefficient as text", "weight: motor: coefficient k1 must be a number",
      with(coefs, function(c) c.motor.mass.k1 = "0.9 kg" end) },
    { "WT-BAD-KEY", "an unknown coefficient", "weight: pump mass coefficients: unknown field 'k2'",
      with(coefs, function(c) c.pump.mass.k2 = 1 end) },
    { "WT-BAD-FLAG", "an illustrative flag that is no boolean", "coefficients.illustrative must be true or false",
      with(coefs, function(c) c.illustrative = "yes" end) },
    { "WT-BAD-VALVES", "no valve count", "weight: cylinder: opts.valves (n_V, the number of valves in the valve block) is required",
      coefs, { piping = 0 } },
    { "WT-BAD-HLIM", "a height limit of the wrong dimension", "weight: opts.h_lim:",
      coefs, { valves = 6, h_lim = "80 kg" } },
    { "WT-BAD-ACC", "an accumulator without its volume", "weight: accumulator: opts.accumulator needs its cooling surface",
      coefs, { valves = 6, accumulator = { surface = "0.2 m^2" } } },
    { "WT-BAD-OPT", "an unknown option", "weight: options: unknown field 'hlim'", coefs, { valves = 6, hlim = 0.1 } },
    { "WT-BAD-BORE", "a cylinder lower than its bore (h_Zyl = 0.9 d_Z)", "must exceed the piston diameter d_Z = 0.0792082 m",
      with(coefs, function(c) c.cylinder.size.k0, c.cylinder.size.k1 = 0, 0.9 end) },
  }
  for _, c in ipairs(cases) do
    local msg = refused(c[4], c[5])
    t:truth(c[1], c[2] .. " is refused: " .. msg, msg:find(c[3], 1, true) ~= nil and msg:find("^weight%.lua:%d+:") ~= nil,
            "expected '" .. c[3] .. "' at this file's line")
  end
  local msg = refused(coefs, OPTS, { architecture = "fpvs" })
  t:truth("WT-BAD-DESIGN", "not a design: " .. msg, msg:find("argument 1 must be an eha.design result", 1, true) ~= nil)
end)
