-- ehalab.weight: the weight and envelope of an eha.design result
-- (Frischemeier section 4).  The paper gives the regression forms, not their
-- coefficients: the coefficients are an input, one table per component, and
-- a set marked illustrative carries that mark into the result and its sheet.
-- The numbers are src/design/weight.c's; this file reads the design, the
-- coefficients with their units and the options, and writes the sheet.
--   weight.estimate(d, coefficients, opts) -> an estimate; est:text()
-- See ehalab-lua(7), DESIGN, "Weight and envelope".
local core = require "ehalab.core"

local M = {}
local Estimate = {}
Estimate.__index = Estimate

local PI = math.pi
local FORMS = core._weight_forms

M.ILLUSTRATIVE = "illustrative coefficients, not data"

local function fail(level, fmt, ...) error(string.format(fmt, ...), level + 1) end

local function known(t, keys, what, level)
  for k in pairs(t) do
    local ok = false
    for _, name in ipairs(keys) do ok = ok or k == name end
    if not ok then
      fail(level + 1, "weight: %s: unknown field '%s' (known: %s)", what, tostring(k), table.concat(keys, ", "))
    end
  end
end

-- a quantity of opts (a number in SI or a string with units), nil when absent
local function si(v, unit, what, level)
  if v == nil then return nil end
  local ok, x = pcall(core.units.si, v, unit)
  if not ok then fail(level + 1, "weight: %s: %s", what, (tostring(x):gsub("^units%.si: ", ""))) end
  if x ~= x or x == math.huge or x == -math.huge then fail(level + 1, "weight: %s = %s is not a finite number", what, tostring(v)) end
  return x
end

--[[
The coefficients of each form and their SI basis: a unit means the
coefficient may also be a string with units of that dimension
("60 kg/L"); nil, a plain number (dimensionless, or a power law's factor
whose unit depends on its exponent: kg/(N m)^k1, m^3/(N m)^k1).
]]
local COEF = {
  cylinder = { mass = { { "k0", "kg" }, { "k1", "kg/m^3" }, { "k2", "kg" } },
               size = { { "k0", "m" }, { "k1" }, { "k2", "m" }, { "k3" }, { "k4", "m" }, { "k5" } } },
  pump = { mass = { { "k0", "kg" }, { "k1", "kg/m^3" } },                -- k1 per m^3/rad
           size = { { "k0", "m" }, { "k1", "rad/m^3" }, { "lambda" } } },
  motor = { mass = { { "k0" }, { "k1" } }, size = { { "k0" }, { "k1" }, { "ld", "range" } } },
  accumulator = { mass = { { "k0", "kg" }, { "k1", "kg/m^2" }, { "k2", "kg/m^3" } }, size = { { "ld", "range" } } },
  electronics = { mass = { { "k0", "kg" }, { "k1", "kg/W" } },
                  size = { { "surface", "m^2/W" }, { "thickness", "m" }, { "lb" } } },
}
local PARTS = { "cylinder", "pump", "motor", "accumulator", "electronics" }

-- one coefficient table (coefficients[part][tab]) as SI numbers; a missing coefficient names itself and its form
local function read_coefs(c, part, tab, level)
  local form = FORMS[part][tab]
  local what = (tab == "size" and "size " or "") .. "coefficient"
  local t = c[tab]
  if t == nil then fail(level + 1, "weight: %s: the %s coefficients (coefficients.%s.%s) are missing (%s)", part,
                        tab == "size" and "size" or "mass", part, tab, form) end
  if type(t) ~= "table" then fail(level + 1, "weight: %s: coefficients.%s.%s must be a table, got a %s", part, part, tab, type(t)) end
  local names = {}
  for i, k in ipairs(COEF[part][tab]) do names[i] = k[1] end
  known(t, names, part .. " " .. tab .. " coefficients", level + 1)
  local out = {}
  for _, k in ipairs(COEF[part][tab]) do
    local name, unit, v = k[1], k[2], t[k[1]]
    if v == nil then fail(level + 1, "weight: %s: %s %s is missing (%s)", part, what, name, form) end
    if unit == "range" then
      if type(v) ~= "table" or type(v[1]) ~= "number" or type(v[2]) ~= "number" then
        fail(level + 1, "weight: %s: %s %s must be the l/d range { min, max }, got %s (%s)", part, what, name, tostring(v), form)
      end
      out[name] = { v[1], v[2] }
    elseif unit then
      out[name] = si(v, unit, string.format("%s: %s %s", part, what, name), level + 1)
    elseif type(v) ~= "number" then
      fail(level + 1, "weight: %s: %s %s must be a number (%s in the SI basis), got %s", part, what, name,
           form, tostring(v))
    else
      out[name] = v
    end
  end
  return out
end

-- a component's coefficients: { mass = {...}, size = {...} } (size only with the envelope)
local function component(coefs, part, envelope, level)
  local c = coefs[part]
  if c == nil then fail(level + 1, "weight: %s: coefficients.%s is missing (%s)", part, part, FORMS[part].mass) end
  if type(c) ~= "table" then fail(level + 1, "weight: %s: coefficients.%s must be a table, got a %s", part, part, type(c)) end
  known(c, { "mass", "size" }, "coefficients." .. part, level + 1)
  return { mass = read_coefs(c, part, "mass", level + 1), size = envelope and read_coefs(c, part, "size", level + 1) or nil }
end

local function is_design(d)
  return type(d) == "table" and type(d.rating) == "table" and type(d.area) == "number"
    and type(d.displacement) == "number" and (d.architecture == "fpvs" or d.architecture == "vpfs")
end

--[[
weight.estimate(d, coefficients, opts)
  d             an eha.design result (d.area, d.displacement, d.stroke, d.rating, d.architecture)
  coefficients  { cylinder = { mass = { k0, k1, k2 }, size = { k0 .. k5 } },
                  pump = { mass = { k0, k1 }, size = { k0, k1, lambda } },
                  motor = { mass = { k0, k1 }, size = { k0, k1, ld = { min, max } } },
                  accumulator = { mass = { k0, k1, k2 }, size = { ld = { min, max } } },
                  electronics = { mass = { k0, k1 }, size = { surface, thickness, lb } },
                  illustrative = true | false, label = "...", note = "..." }
  opts          { valves = n_V (required), rod =, stroke =, h_lim =, l_lim =, piping =,
                  accumulator = { surface =, volume =, body_volume = } (the accumulator is estimated with it),
                  electronics = false (EHA-SM without its power electronics), motor_power =,
                  electronics_power =, envelope = false (the masses only) }
]]
function M.estimate(d, coefs, opts)
  local L = 2    -- level of the caller of weight.estimate, seen from here
  if not is_design(d) then
    fail(L, "weight.estimate: argument 1 must be an eha.design result (with area, displacement, rating, architecture), got %s",
         type(d) == "table" and "a table without them" or type(d))
  end
  if type(coefs) ~= "table" then fail(L, "weight.estimate: argument 2 (the coefficients) must be a table, got %s", type(coefs)) end
  opts = opts or {}
  if type(opts) ~= "table" then fail(L, "weight.estimate: argument 3 (the options) must be a table, got %s", type(opts)) end
  known(coefs, { "cylinder", "pump", "motor", "accumulator", "electronics", "illustrative", "label", "note" },
        "coefficients", L)
  known(opts, { "valves", "rod", "stroke", "h_lim", "l_lim", "piping", "accumulator", "electronics", "motor_power",
                "electronics_power", "envelope" }, "options", L)
  if coefs.illustrative ~= nil and type(coefs.illustrative) ~= "boolean" then
    fail(L, "weight: coefficients.illustrative must be true or false, got %s", tostring(coefs.illustrative))
  end
  if coefs.label ~= nil and type(coefs.label) ~= "string" then
    fail(L, "weight: coefficients.label must be a string, got a %s", type(coefs.label))
  end
  local envelope = opts.envelope ~= false
  local arch, r = d.architecture, d.rating
  local sm = arch == "fpvs"

  -- what the design gives
  local stroke = si(opts.stroke, "m", "opts.stroke", L) or d.stroke
  if stroke == nil then
    fail(L, "weight: cylinder: the stroke x_max - x_min is unknown: give the design's requirements.stroke or opts.stroke "
         .. "(V_H = A_Z (x_max - x_min))")
  end
  if opts.valves == nil then
    fail(L, "weight: cylinder: opts.valves (n_V, the number of valves in the valve block) is required (%s)", FORMS.cylinder.mass)
  end
  if type(opts.valves) ~= "number" then fail(L, "weight: cylinder: opts.valves must be a number, got %s", tostring(opts.valves)) end
  -- the motor's rating: the DC motor's continuous rating (3.2) at n_max; the induction motor's design load
  -- M_90 = 0.9 M_k at n_90 (3.1), over n_syn
  local P_mot, n_mot, basis
  if sm then
    P_mot, n_mot = r.P_cont, d.inputs.n_max
    basis = "P_cont = M_cont n_max (3.2)"
  else
    P_mot, n_mot = 0.9 * r.M_k * r.n_90, d.inputs.n_syn
    basis = "P = M_90 n_90 = 0.9 M_k n_90 (3.1), n = n_syn"
  end
  if opts.motor_power ~= nil then
    P_mot, basis = si(opts.motor_power, "W", "opts.motor_power", L), "opts.motor_power"
  end
  local want_pe = sm and opts.electronics ~= false
  if opts.electronics ~= nil and type(opts.electronics) ~= "boolean" then
    fail(L, "weight: opts.electronics must be false (no power electronics) or true, got %s", tostring(opts.electronics))
  end
  local P_dc = si(opts.electronics_power, "W", "opts.electronics_power", L) or (sm and r.P_cont or nil)

  local acc
  if opts.accumulator ~= nil then
    if type(opts.accumulator) ~= "table" then
      fail(L, "weight: opts.accumulator must be { surface =, volume =, body_volume = }, got a %s", type(opts.accumulator))
    end
    known(opts.accumulator, { "surface", "volume", "body_volume" }, "opts.accumulator", L)
    acc = { surface = si(opts.accumulator.surface, "m^2", "accumulator: surface", L),
            volume = si(opts.accumulator.volume, "m^3", "accumulator: volume", L),
            body = si(opts.accumulator.body_volume, "m^3", "accumulator: body_volume", L) }
    if acc.surface == nil or acc.volume == nil then
      fail(L, "weight: accumulator: opts.accumulator needs its cooling surface A_Acc (surface, eq 7) and its fluid volume "
           .. "V_Acc (volume) (%s)", FORMS.accumulator.mass)
    end
    acc.body = acc.body or acc.volume
  end

  -- the coefficients of every part estimated
  local k = { cylinder = component(coefs, "cylinder", envelope, L), pump = component(coefs, "pump", envelope, L),
              motor = component(coefs, "motor", envelope, L) }
  if acc then k.accumulator = component(coefs, "accumulator", envelope, L) end
  if want_pe then k.electronics = component(coefs, "electronics", envelope, L) end

  local w = { area = d.area, rod = si(opts.rod, "m", "opts.rod", L) or 0, stroke = stroke, valves = opts.valves,
              V_g = d.displacement, P_mot = P_mot, n_mot = n_mot, envelope = envelope,
              h_lim = si(opts.h_lim, "m", "opts.h_lim", L), l_lim = si(opts.l_lim, "m", "opts.l_lim", L),
              piping = si(opts.piping, "m", "opts.piping", L) or 0 }
  for part, c in pairs(k) do w[part] = c end
  if acc then w.A_acc, w.V_acc, w.V_acc_body = acc.surface, acc.volume, acc.body end
  if want_pe then w.P_dc = P_dc end
  local o, why = core._weight(w)
  if not o then fail(L, "%s", why) end

  local illustrative = coefs.illustrative == true
  local est = setmetatable({
    architecture = arch, illustrative = illustrative,
    label = coefs.label or (illustrative and M.ILLUSTRATIVE or nil), note = coefs.note,
    total_mass = o.total, raw = o, motor_basis = basis, valves = opts.valves, stroke = stroke,
  }, Estimate)
  local comp = {
    cylinder = { mass = o.mass.cylinder, stroke_volume = o.V_H, valves = opts.valves },
    pump = { mass = o.mass.pump, displacement = d.displacement },
    motor = { mass = o.mass.motor, torque = o.M_nom, power = P_mot, speed = n_mot },
  }
  if acc then comp.accumulator = { mass = o.mass.accumulator, surface = acc.surface, volume = acc.volume, body_volume = acc.body } end
  if want_pe then comp.electronics = { mass = o.mass.electronics, power = P_dc } end
  if envelope then
    local c = comp.cylinder
    c.d, c.h, c.b, c.l = o.d_Z, o.h_zyl, o.b_zyl, o.l_zyl
    comp.pump.d, comp.pump.l = o.d_P, o.l_P
    local m = comp.motor
    m.volume, m.ld, m.d, m.l, m.binding_rule = o.V_mot, o.ld_mot, o.d_mot, o.l_mot, o.bind_mot
    if acc then
      local a = comp.accumulator
      a.ld, a.d, a.l, a.binding_rule = o.ld_acc, o.d_acc, o.l_acc, o.bind_acc
    end
    if want_pe then
      local e = comp.electronics
      e.surface, e.l, e.b, e.h = o.A_pe, o.l_pe, o.b_pe, o.h_pe
    end
    local v = {}
    for i, x in ipairs(o.violations) do
      v[i] = { rule = x.rule, part = x.part, value = x.value, limit = x.limit, excess = x.excess,
               text = M._violation_text(x, o.piping_added and w.piping > 0) }
    end
    est.envelope = { height = o.height, length = o.length, width = o.width, tallest = o.tallest, longest = o.longest,
                     piping = o.piping_added and w.piping or 0, binding_rule = o.binding,
                     binding = { motor = o.bind_mot, accumulator = acc and o.bind_acc or nil },
                     h_lim = w.h_lim, l_lim = w.l_lim, violations = v, met = #v == 0 }
  end
  est.components = comp
  est.sheet = est:_sheet()
  return est
end

local RULE_TEXT = {
  l_Zyl = "rule 1 (do not exceed l_Zyl)", h_lim = "rule 2 (the largest allowable height h_lim)",
  l_lim = "rule 3 (the largest allowable length l_lim)",
}

-- "rule 2 (...) not met: the motor's diameter 112 mm exceeds h_lim = 100 mm by 12 mm"; piping: the
-- cylinder's height carries the piping margin
function M._violation_text(v, piping)
  local what = v.rule == "h_lim" and (v.part == "cylinder" and (piping and "the cylinder's height with the piping"
                                                                or "the cylinder's height") or "the " .. v.part .. "'s diameter")
    or (v.part == "motor" and "the motor and pump line" or "the " .. v.part .. "'s length")
  local lim = v.rule == "l_Zyl" and "l_Zyl" or v.rule
  return string.format("%s not met: %s %.4g mm exceeds %s = %.4g mm by %.4g mm", RULE_TEXT[v.rule] or v.rule, what,
                       v.value * 1e3, lim, v.limit * 1e3, v.excess * 1e3)
end

local BINDING_TEXT = {
  l_Zyl = "rule 1: its line fills l_Zyl", h_lim = "rule 2: its diameter is h_lim", l_lim = "rule 3: its line is l_lim",
  ld_min = "the l/d range's lower end", ld_max = "the l/d range's upper end (the slimmest)",
}

local T1, T2 = "(section 4, table 1)", "(section 4, table 2)"

-- the estimate's sheet: { quantity, value, unit, equation } rows
function Estimate:_sheet()
  local rows, c, o = {}, self.components, self.raw
  local function add(q, v, unit, eq) rows[#rows + 1] = { q, v, unit, eq } end
  add("coefficient set", self.illustrative and "ILLUSTRATIVE" or "given", "",
      self.label or "the caller's coefficients (Frischemeier section 4 gives the forms only)")
  add("stroke volume V_H", o.V_H * 1e6, "cm^3", "V_H = A_Z (x_max - x_min) " .. T1)
  add("cylinder with valve block", c.cylinder.mass, "kg", string.format("%s, n_V = %d %s", FORMS.cylinder.mass,
      self.valves, T1))
  add("axial piston pump", c.pump.mass, "kg", string.format("%s, V_g = %.4g cm^3/rev %s", FORMS.pump.mass,
      c.pump.displacement * 2 * PI * 1e6, T1))
  add("motor nominal torque M_nom", o.M_nom, "N m", "P_mot,cont / n_mot,max, " .. self.motor_basis)
  add(self.architecture == "fpvs" and "DC motor" or "AC (induction) motor", c.motor.mass, "kg", FORMS.motor.mass .. " " .. T1)
  if c.accumulator then
    add("accumulator", c.accumulator.mass, "kg", string.format("%s, A_Acc = %.4g m^2, V_Acc = %.4g L %s",
        FORMS.accumulator.mass, c.accumulator.surface, c.accumulator.volume * 1e3, T1))
  else
    add("accumulator", 0, "kg", "not estimated: no opts.accumulator (A_Acc, V_Acc)")
  end
  if c.electronics then
    add("power electronics", c.electronics.mass, "kg", string.format("%s, P_DC,cont = %.4g kW %s", FORMS.electronics.mass,
        c.electronics.power * 1e-3, T1))
  elseif self.architecture == "vpfs" then
    add("power electronics", 0, "kg", "none: the EHA-SP's induction motor runs on the grid (section 4, table 1: EHA-SM only)")
  else
    add("power electronics", 0, "kg", "not estimated (opts.electronics = false)")
  end
  add("total wet mass", self.total_mass, "kg", "the sum")
  local e = self.envelope
  if e then
    add("piston diameter d_Z", c.cylinder.d * 1e3, "mm", "d_Z^2 = 4 A_Z / pi + d_rod^2")
    add("cylinder height h_Zyl", c.cylinder.h * 1e3, "mm", "h_Zyl = k0 + k1 d_Z " .. T2)
    add("cylinder width b_Zyl", c.cylinder.b * 1e3, "mm", "b_Zyl = k2 + k3 d_Z^2 / h_Zyl " .. T2)
    add("cylinder length l_Zyl", c.cylinder.l * 1e3, "mm", "l_Zyl = k4 + k5 (x_max - x_min) " .. T2)
    add("pump length l_P", c.pump.l * 1e3, "mm", "l_P = (2/3) k0 cbrt(1 + k1 V_g) " .. T2)
    add("pump diameter d_P", c.pump.d * 1e3, "mm", "d_P = (2 / sqrt(pi)) l_P / lambda_P " .. T2)
    add("motor volume V_mot", c.motor.volume * 1e6, "cm^3", "V_mot = k0 M_nom^k1 " .. T2)
    add("motor l/d", c.motor.ld, "", "set by " .. (BINDING_TEXT[c.motor.binding_rule] or c.motor.binding_rule))
    add("motor diameter d_mot", c.motor.d * 1e3, "mm", "V_mot = (pi/4) d_mot^2 l_mot " .. T2)
    add("motor length l_mot", c.motor.l * 1e3, "mm", "l_mot = (l/d) d_mot")
    if c.accumulator then
      add("accumulator l/d", c.accumulator.ld, "", "set by " .. (BINDING_TEXT[c.accumulator.binding_rule] or c.accumulator.binding_rule))
      add("accumulator diameter d_Acc", c.accumulator.d * 1e3, "mm", string.format("(pi/4) d^2 l = V_Acc,body = %.4g L (section 4)",
          c.accumulator.body_volume * 1e3))
      add("accumulator length l_Acc", c.accumulator.l * 1e3, "mm", "l_Acc = (l/d) d_Acc")
    end
    if c.electronics then
      add("electronics cooling surface", c.electronics.surface, "m^2", "A_PWM = surface P_DC,cont (a cuboid, section 4)")
      add("electronics l x b x h", string.format("%.0f x %.0f x %.0f", c.electronics.l * 1e3, c.electronics.b * 1e3,
          c.electronics.h * 1e3), "mm", "2 (l b + l h + b h) = A_PWM, l / b = lb (not placed in the envelope)")
    end
    add("envelope height", e.height * 1e3, "mm", string.format("the largest diameter: the %s%s (section 4)", e.tallest,
        e.tallest == "cylinder" and string.format(", plus %.4g mm for the piping", e.piping * 1e3) or ""))
    add("envelope length", e.length * 1e3, "mm", string.format("the longest: %s (section 4)",
        e.longest == "motor" and "the motor and pump line" or "the " .. e.longest))
    add("envelope width", e.width * 1e3, "mm", "max(d_mot, d_P) + b_Zyl + d_Acc (section 4)")
    add("binding rule", e.binding_rule, "", "the last rule that set an l/d (rules 1-3 in the paper's order)")
    for _, v in ipairs(e.violations) do add("not met: " .. v.rule .. " (" .. v.part .. ")", v.excess * 1e3, "mm", v.text) end
  end
  return rows
end

-- the sheet as an aligned text table, the coefficient set's label above it
function Estimate:text()
  local rows = {}
  for i, r in ipairs(self.sheet) do
    rows[i] = { r[1], type(r[2]) == "number" and string.format("%.4g", r[2]) or tostring(r[2]), r[3], r[4] }
  end
  local head = self.illustrative and ("ILLUSTRATIVE: " .. self.label .. "\n") or ""
  return head .. require("ehalab").text_table { header = { "quantity", "value", "unit", "from" }, rows = rows }
end

return M
