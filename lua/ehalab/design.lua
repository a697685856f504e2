-- ehalab.design: from requirements to rated components and a simulatable
-- actuator (Frischemeier section 3).  The numbers are src/design/rating.c's;
-- this file reads the requirements with their units, writes the design sheet
-- (every value with the equation that produced it) and builds the actuator.
--   eha.design{ architecture = "fpvs" | "vpfs", requirements = {...}, pump = {...}, motor = {...} }
-- See ehalab-lua(7), DESIGN.
local core = require "ehalab.core"

local M = {}
local Design = {}
Design.__index = Design

local PI = math.pi

-- raised at the caller of eha.design (level 3: fail <- the reader <- eha.design's caller is one more)
local function fail(level, fmt, ...) error(string.format(fmt, ...), level + 1) end

local function si(v, unit, what, level)
  if v == nil then return nil end
  local ok, x = pcall(core.units.si, v, unit)
  if not ok then fail(level + 1, "design: %s: %s", what, tostring(x):gsub("^units%.si: ", "")) end
  return x
end

local function known(t, keys, what, level)
  for k in pairs(t) do
    local okk = false
    for _, name in ipairs(keys) do okk = okk or k == name end
    if not okk then fail(level + 1, "design: %s: unknown field '%s' (known: %s)", what, tostring(k), table.concat(keys, ", ")) end
  end
end

local function req_table(t, what, level)
  if type(t) ~= "table" then fail(level + 1, "design: '%s' must be a table, got a %s", what, type(t)) end
  return t
end

-- a normalised torque-speed curve { speed = { n/n_max ... }, torque = { M/M_max ... } } as x, y
local function read_curve(c, what, level)
  if c == nil then return nil end
  req_table(c, what, level + 1)
  known(c, { "speed", "torque" }, what, level + 1)
  if type(c.speed) ~= "table" or type(c.torque) ~= "table" then
    fail(level + 1, "design: %s must be { speed = { n/n_max, ... }, torque = { M/M_max, ... } }", what)
  end
  return { x = c.speed, y = c.torque }
end

--[[
eha.design{ architecture =, requirements = { stall =, op1 = { force =, velocity = } | { power =, velocity = },
                                              op2 = { velocity =, force = }, p_max =, damper =, stroke = },
            pump = { leak_speed =, leak_pressure = | leak_pressure_share =, eta_hm = },
            motor = fpvs: { speed_max =, op1_speed = 0.9, safety = 1, bus_voltage =, emf_share = 0.85,
                            continuous = {...}, peak = {...} }
                    vpfs: { supply_frequency =, pole_pairs = | sync_speed =, breakdown_slip =, safety = 1,
                            margin = 1 } }
]]
function M.design(spec)
  local L = 2    -- level of the caller of eha.design, seen from here
  req_table(spec, "the design", L)
  known(spec, { "architecture", "requirements", "pump", "motor" }, "options", L)
  local arch = spec.architecture
  if arch ~= "fpvs" and arch ~= "vpfs" then
    fail(L, "design: 'architecture' must be \"fpvs\" (EHA-SM: fixed pump, DC motor) or \"vpfs\" (EHA-SP: servopump, "
         .. "induction motor), got %s", tostring(arch))
  end
  local rq = req_table(spec.requirements, "requirements", L)
  known(rq, { "stall", "op1", "op2", "p_max", "damper", "stroke", "settling" }, "requirements", L)
  local F0 = si(rq.stall, "N", "requirements.stall", L)
  if F0 == nil then fail(L, "design: requirements.stall (OP0, the stall load, e.g. \"102 kN\") is required") end
  local op1 = req_table(rq.op1, "requirements.op1", L)
  known(op1, { "force", "velocity", "power" }, "requirements.op1", L)
  local v1 = si(op1.velocity, "m/s", "requirements.op1.velocity", L)
  if v1 == nil then fail(L, "design: requirements.op1.velocity is required (the speed at the largest power)") end
  local F1 = si(op1.force, "N", "requirements.op1.force", L)
  local P1 = si(op1.power, "W", "requirements.op1.power", L)
  if (F1 == nil) == (P1 == nil) then fail(L, "design: requirements.op1 needs its force or its power, one of them") end
  if F1 == nil then F1 = P1 / v1 end
  local op2 = rq.op2 and req_table(rq.op2, "requirements.op2", L) or {}
  known(op2, { "force", "velocity" }, "requirements.op2", L)
  local v2 = si(op2.velocity, "m/s", "requirements.op2.velocity", L) or v1
  local F2 = si(op2.force, "N", "requirements.op2.force", L) or (op2.velocity == nil and F1 or 0)
  -- the EHA study's method (De Negri 2008): a position loop of first order that settles a step x_s to the
  -- band eps in t_s has K_v = ln(1/eps) / t_s and starts at its largest speed K_v x_s: a speed to reach
  local settle
  if rq.settling ~= nil then
    local st = req_table(rq.settling, "requirements.settling", L)
    known(st, { "step", "time", "band" }, "requirements.settling", L)
    local x_s, t_s = si(st.step, "m", "requirements.settling.step", L), si(st.time, "s", "requirements.settling.time", L)
    local eps = si(st.band or 0.02, "%", "requirements.settling.band", L)
    if not (x_s and x_s > 0 and t_s and t_s > 0) then
      fail(L, "design: requirements.settling needs step > 0 and time > 0 (the largest step and its settling time)")
    end
    if not (eps > 0 and eps < 1) then fail(L, "design: requirements.settling.band = %g is out of range (accepted: (0, 1))", eps) end
    local K_v = math.log(1 / eps) / t_s
    settle = { step = x_s, time = t_s, band = eps, K_v = K_v, velocity = K_v * x_s }
    if settle.velocity > v2 then v2, F2 = settle.velocity, (op2.force ~= nil and F2 or 0) end
  end
  local p_max = si(rq.p_max, "Pa", "requirements.p_max", L)
  if p_max == nil then fail(L, "design: requirements.p_max (the largest pump pressure, e.g. \"20.7 MPa\") is required") end
  local k_by = si(rq.damper or 0, "N*s^2/m^2", "requirements.damper", L)
  local stroke = si(rq.stroke, "m", "requirements.stroke", L)

  local pu = req_table(spec.pump or {}, "pump", L)
  known(pu, { "leak_speed", "leak_pressure", "leak_pressure_share", "eta_hm", "eta_vol_map", "eta_hm_map" }, "pump", L)
  -- a map { speed = { n/n_ref }, pressure = { p/p_max }, value = { { row per speed }, ... } } as x, y, z
  local function read_map(m, what)
    if m == nil then return nil end
    req_table(m, what, L + 1)
    known(m, { "speed", "pressure", "value" }, what, L + 1)
    if type(m.speed) ~= "table" or type(m.pressure) ~= "table" or type(m.value) ~= "table" or #m.value ~= #m.speed then
      fail(L + 1, "design: %s must be { speed = { n/n_ref, ... }, pressure = { p/p_max, ... }, value = { { a row per speed }, ... } }", what)
    end
    local z = {}
    for i, row in ipairs(m.value) do
      if type(row) ~= "table" or #row ~= #m.pressure then
        fail(L + 1, "design: %s: row %d needs %d values, one per pressure", what, i, #m.pressure)
      end
      for j = 1, #row do z[#z + 1] = row[j] end
    end
    return { x = m.speed, y = m.pressure, z = z }
  end
  local A = F0 / p_max
  local K_Lp = si(pu.leak_pressure, "m^3/(s*Pa)", "pump.leak_pressure", L)
  if K_Lp == nil and pu.leak_pressure_share ~= nil then
    K_Lp = si(pu.leak_pressure_share, "%", "pump.leak_pressure_share", L) * A * v1 / p_max
  end
  local rate = { kind = arch == "fpvs" and "sm" or "sp", F0 = F0, F1 = F1, v1 = v1, F2 = F2, v2 = v2, p_max = p_max,
                 k_by = k_by, K_Lin = si(pu.leak_speed or 0, "%", "pump.leak_speed", L), K_Lp = K_Lp or 0,
                 eta_hm = si(pu.eta_hm or 1, "%", "pump.eta_hm", L),
                 vol_map = read_map(pu.eta_vol_map, "pump.eta_vol_map"), hm_map = read_map(pu.eta_hm_map, "pump.eta_hm_map") }
  local mo = req_table(spec.motor or {}, "motor", L)
  if arch == "vpfs" then
    known(mo, { "supply_frequency", "pole_pairs", "sync_speed", "breakdown_slip", "safety", "margin" }, "motor", L)
    local n_syn = si(mo.sync_speed, "rad/s", "motor.sync_speed", L)
    if n_syn == nil then
      local f = si(mo.supply_frequency, "Hz", "motor.supply_frequency", L)
      if f == nil or mo.pole_pairs == nil then
        fail(L, "design: the induction motor needs sync_speed, or supply_frequency and pole_pairs (3.1: n_syn = f/p)")
      end
      n_syn = 2 * PI * f / mo.pole_pairs
    end
    rate.n_syn, rate.s_k = n_syn, mo.breakdown_slip
    rate.S_AC, rate.margin = mo.safety or 1, mo.margin or 1
  else
    known(mo, { "speed_max", "op1_speed", "safety", "bus_voltage", "emf_share", "continuous", "peak" }, "motor", L)
    rate.n_max = si(mo.speed_max, "rad/s", "motor.speed_max", L)
    if rate.n_max == nil then fail(L, "design: motor.speed_max (the DC motor's largest speed, e.g. \"10000 rpm\") is required") end
    if mo.op1_speed == "optimal" then rate.op1_share = 0          -- the share of least motor power (3.2)
    elseif mo.op1_speed ~= nil and type(mo.op1_speed) ~= "number" then
      fail(L, "design: motor.op1_speed must be n_1/n_max in (0, 1] or \"optimal\" (the least motor power), got %s",
           tostring(mo.op1_speed))
    else rate.op1_share = mo.op1_speed or 0.9 end
    rate.S_DC = mo.safety or 1
    rate.u_bus = si(mo.bus_voltage or 0, "V", "motor.bus_voltage", L)
    rate.emf_share = mo.emf_share or 0.85
    rate.cont = read_curve(mo.continuous, "motor.continuous", L)
    rate.peak = read_curve(mo.peak, "motor.peak", L)
  end
  local o, why = core._rate(rate)
  if not o then fail(L, "%s", why) end
  local d = setmetatable({ architecture = arch, inputs = rate, stroke = stroke, motor_spec = mo, rating = o,
                           settling = settle, spec = spec }, Design)
  d.area, d.flow_max, d.displacement = o.area, o.q_max, o.D
  d.op = {
    [0] = { force = F0, velocity = 0, pressure = o.pL0, speed = o.n0, torque = o.M0 },
    { force = o.F1, velocity = v1, pressure = o.pL1, speed = o.n1, torque = o.M1, power = o.P1, eta_vol = o.eta_vol1 },
    { force = o.F2, velocity = v2, pressure = o.pL2, speed = o.n2, torque = o.M2, power = o.P2, eta_vol = o.eta_vol2 },
  }
  d.sheet = d:_sheet()
  return d
end

--[[
eha.surface_requirements{ deflection = { ... }, hinge_moment = { ... }, rate =, lever_arm =,
                          kinematics = "crank" | "linear", friction =, damper =, inertia =, acceleration = }
The actuator's requirements from the control surface's load profile
through the linkage (Frischemeier section 2, Fig 3 a: x = f(delta), the
lever arm): at each deflection delta_i (rad, or "deg" strings) the hinge
moment M_i (N m, opposing the deflection) and the surface rate (rad/s),
the crank x = r sin(delta) with the effective arm r cos(delta) (or a linear
linkage x = r delta, arm r); the actuator force F = (M + J alpha) / arm +
friction, its speed v = arm rate; a parallel damper adds k_by v^2.
OP0 is the largest force, OP1 the point of largest power F v, OP2 the
largest speed with its force; the stroke is x(delta_max) - x(delta_min).
Returns the requirements table eha.design takes, and `points`.
]]
function M.surface_requirements(spec)
  local L = 2
  req_table(spec, "the surface", L)
  known(spec, { "deflection", "hinge_moment", "rate", "lever_arm", "kinematics", "friction", "damper", "inertia",
                "acceleration" }, "surface_requirements", L)
  local defl, mom = spec.deflection, spec.hinge_moment
  if type(defl) ~= "table" or type(mom) ~= "table" or #defl < 2 or #defl ~= #mom then
    fail(L, "design: surface_requirements needs deflection and hinge_moment lists of one length, at least 2")
  end
  local r = si(spec.lever_arm, "m", "surface_requirements.lever_arm", L)
  if not (r and r > 0) then fail(L, "design: surface_requirements.lever_arm must be > 0 (the crank radius)") end
  local kin = spec.kinematics or "crank"
  if kin ~= "crank" and kin ~= "linear" then
    fail(L, "design: surface_requirements.kinematics must be \"crank\" (x = r sin delta) or \"linear\" (x = r delta)")
  end
  local rates = type(spec.rate) == "table" and spec.rate or nil
  local rate = rates == nil and si(spec.rate, "rad/s", "surface_requirements.rate", L) or nil
  if rates == nil and not (rate and rate > 0) then
    fail(L, "design: surface_requirements.rate (the surface rate, e.g. \"40 deg/s\", or a list per deflection) must be > 0")
  end
  local friction = si(spec.friction or 0, "N", "surface_requirements.friction", L)
  local k_by = si(spec.damper or 0, "N*s^2/m^2", "surface_requirements.damper", L)
  local J = si(spec.inertia or 0, "kg*m^2", "surface_requirements.inertia", L)
  local alpha = si(spec.acceleration or 0, "rad/s^2", "surface_requirements.acceleration", L)
  local points, x_lo, x_hi = {}, math.huge, -math.huge
  local op0, op1, op2
  for i = 1, #defl do
    local d = si(defl[i], "rad", "surface_requirements.deflection[" .. i .. "]", L)
    local m = si(mom[i], "N*m", "surface_requirements.hinge_moment[" .. i .. "]", L)
    local w = rates and si(rates[i], "rad/s", "surface_requirements.rate[" .. i .. "]", L) or rate
    local x, arm = r * d, r
    if kin == "crank" then x, arm = r * math.sin(d), r * math.cos(d) end
    if not (arm > 0) then fail(L, "design: at deflection %g deg the crank's arm r cos(delta) is %g m: beyond 90 deg", d * 180 / PI, arm) end
    local v = arm * w
    local F = (math.abs(m) + J * alpha) / arm + friction + k_by * v * v
    local p = { deflection = d, x = x, arm = arm, force = F, velocity = v, power = F * v }
    points[i] = p
    x_lo, x_hi = math.min(x_lo, x), math.max(x_hi, x)
    if not op0 or F > op0.force then op0 = p end
    if not op1 or p.power > op1.power then op1 = p end
    if not op2 or v > op2.velocity or (v == op2.velocity and F > op2.force) then op2 = p end
  end
  return { stall = op0.force, op1 = { force = op1.force, velocity = op1.velocity },
           op2 = { force = op2.force, velocity = op2.velocity }, stroke = x_hi - x_lo }, points
end

local function rpm(w) return w * 60 / (2 * PI) end

-- the design sheet: { quantity, value, unit, equation } rows, requirement first
function Design:_sheet()
  local o, r, rows = self.rating, self.inputs, {}
  local function add(q, v, unit, eq) rows[#rows + 1] = { q, v, unit, eq } end
  add("stall load F0 (OP0)", r.F0 * 1e-3, "kN", "requirement")
  add("OP1 load F1 (with the damper)", o.F1 * 1e-3, "kN", r.k_by > 0 and "F1 + k_by v1^2 (Fig 3 a)" or "requirement")
  add("OP1 speed v1", r.v1 * 1e3, "mm/s", "requirement")
  local st = self.settling
  if st then
    add("settling: largest step", st.step * 1e3, "mm", "requirement")
    add("settling: time to the band", st.time, "s", string.format("requirement, band %g %% of the step", 100 * st.band))
    add("settling: loop gain K_v", st.K_v, "1/s", "K_v = ln(1/band) / t_s (first-order loop, EHA study after De Negri)")
    add("settling: largest speed", st.velocity * 1e3, "mm/s", "K_v x_step" .. (st.velocity >= r.v2 and ": OP2's speed" or ""))
  end
  add("OP2 load F2 (with the damper)", o.F2 * 1e-3, "kN", r.k_by > 0 and "F2 + k_by v2^2" or "requirement")
  add("OP2 speed v2", r.v2 * 1e3, "mm/s", st and st.velocity >= r.v2 and "the settling requirement's" or "requirement")
  add("largest pressure p_max", r.p_max * 1e-6, "MPa", "requirement")
  add("piston area A", o.area * 1e4, "cm^2", "A = F0 / p_max (section 3)")
  add("largest flow Q_max", o.q_max * 6e4, "L/min", "Q_max = A v_max")
  add("load pressure at OP1", o.pL1 * 1e-6, "MPa", "p_L1 = F1 / A")
  add("load pressure at OP2", o.pL2 * 1e-6, "MPa", "p_L2 = F2 / A")
  add("displacement from OP1", o.D1 * 2 * PI * 1e6, "cm^3/rev", "eq 1: V_g = (A v1 + K_Lp p_L1) / (n1 (1 - K_Lin))")
  add("displacement from OP2", o.D2 * 2 * PI * 1e6, "cm^3/rev", "eq 1 at OP2")
  add("pump displacement V_g,max", o.D * 2 * PI * 1e6, "cm^3/rev",
      string.format("max of OP1, OP2 (OP%d sizes it)%s", o.sizing_point,
                    self.architecture == "vpfs" and r.margin > 1 and string.format(", x %.3g margin", r.margin) or ""))
  add("volumetric efficiency at OP1", 100 * o.eta_vol1, "%", "eta_vol = A v1 / (V_g n1)")
  if self.architecture == "fpvs" then
    add("OP1 speed share n1/n_max", o.op1_share, "", r.op1_share > 0 and "chosen" or
        string.format("the least continuous motor power, searched (%d ratings, 3.2)", o.evaluations))
  end
  add("motor speed at OP1", rpm(o.n1), "rpm", self.architecture == "vpfs" and "n1 = n_90 (3.1)" or "eq 1 solved for n1")
  add("motor speed at OP2", rpm(o.n2), "rpm", self.architecture == "vpfs" and "eq 4, iterated" or "eq 1 solved for n2")
  add("torque at OP1", o.M1, "N m", "eq 2: M = V_g p_L / eta_hm")
  add("torque at OP2", o.M2, "N m", "eq 2")
  add("shaft power at OP1", o.P1 * 1e-3, "kW", "M1 n1")
  if self.architecture == "vpfs" then
    add("slip at M_90", o.s_90, "", "Kloss at M/M_k = 0.9: s_k 0.9 / (1 + sqrt(1 - 0.81))")
    add("speed at M_90, n_90", rpm(o.n_90), "rpm", "(1 - s_90) n_syn")
    add("break-down torque from OP1", o.M_k1, "N m", "eq 3: M_k,1 = S_AC M1 / 0.9")
    add("break-down torque from OP2", o.M_k2, "N m", string.format("eq 4: S_AC M2 / 0.9 (%d iterations, last change %.2g rad/s)",
        o.iterations, o.residual))
    add("break-down torque M_kipp", o.M_k, "N m", "the larger (3.1)")
    add("holding the stall load", 0, "N m", "the servopump swivels to its leakage: no motor torque (3.1)")
  else
    add("creeping speed holding F0", rpm(o.n0), "rpm", "(0): n0 = K_Lp p_max / (V_g (1 - K_Lin))")
    add("holding torque M0", o.M0, "N m", "(0): V_g p_max / eta_hm")
    add("continuous torque rating", o.M_cont, "N m", "S_DC max(M1 / m_c(n1), M2 / m_c(n2)) (3.2)")
    add("peak torque rating", o.M_peak, "N m", "S_DC M0 / m_p(n0) (3.2)")
    add("continuous power rating", o.P_cont * 1e-3, "kW", "M_cont n_max")
    if o.K_M then
      add("motor constant K_M", o.K_M, "N m/A", string.format("emf_share U_bus / n_max = %.2g U_bus / n_max", r.emf_share))
      add("current at OP1", o.I1, "A", "M1 / K_M")
      add("current holding F0", o.I0, "A", "M0 / K_M")
    end
  end
  return rows
end

--[[
d:with{ requirements = {...}, pump = {...}, motor = {...} }: the design
again with these fields changed (each table merged into the original's, one
level deep: op1 = { velocity = ... } keeps op1's force); d:with{...}:actuator()
builds its actuator from the parts the first one was built from.
]]
function Design:with(changes)
  if type(changes) ~= "table" then fail(1, "design:with: expects a table of changes, got a %s", type(changes)) end
  local function merge(base, over, key)
    local out = {}
    for k, v in pairs(base or {}) do out[k] = v end
    -- an operating point is stated by its force or by its power: the one the change gives replaces the other
    if key == "op1" or key == "op2" then
      if over.force ~= nil then out.power = nil end
      if over.power ~= nil then out.force = nil end
    end
    for k, v in pairs(over or {}) do
      if type(v) == "table" and type(out[k]) == "table" and v.kind == nil then out[k] = merge(out[k], v, k)
      else out[k] = v end
    end
    return out
  end
  local ok, d = pcall(M.design, merge(self.spec, changes))
  if not ok then error(tostring(d):gsub("^[^\n]-ehalab/design%.lua:%d+: ", ""), 2) end
  local parts = self.actuator_parts
  d.actuator_parts = parts
  local base = d.actuator
  d.actuator = function(dd, extra) return base(dd, extra or parts) end
  return d
end

-- the sheet as an aligned text table
function Design:text()
  local rows = {}
  for i, r in ipairs(self.sheet) do rows[i] = { r[1], string.format("%.4g", r[2]), r[3], r[4] } end
  return core.text_table and core.text_table { header = { "quantity", "value", "unit", "from" }, rows = rows }
    or require("ehalab").text_table { header = { "quantity", "value", "unit", "from" }, rows = rows }
end

-- the design as a plain table (for JSON): the requirements and inputs as rated, every sized value, the sheet
function Design:table()
  local rows = {}
  for i, r in ipairs(self.sheet) do rows[i] = { quantity = r[1], value = r[2], unit = r[3], from = r[4] } end
  local inputs = {}
  for k, v in pairs(self.inputs) do if type(v) ~= "table" then inputs[k] = v end end
  local op = {}
  for k = 0, 2 do op[k + 1] = self.op[k] end
  return { architecture = self.architecture, inputs = inputs, rating = self.rating, settling = self.settling,
           operating_points = op, sheet = rows,
           source = "ehalab eha.design: Frischemeier section 3 (doc/papers.md)" }
end

-- d:write_json(path): the design's table as JSON under --out (eha.write_json)
function Design:write_json(path)
  return require("ehalab").write_json(path, self:table())
end

-- the sheet and the operating points in a report (ehalab.report)
function Design:report(rep, opts)
  opts = opts or {}
  local id, title = opts.id or "design", opts.title and (opts.title .. ": ") or ""
  local rows = {}
  for i, r in ipairs(self.sheet) do rows[i] = { r[1], r[2], r[3], r[4] } end
  rep:table { id = id, caption = title .. "design sheet (Frischemeier section 3)", header = { "quantity", "value", "unit", "from" },
              format = { nil, "%.4g" }, rows = rows }
  local v, F = {}, {}
  for k = 0, 2 do v[k + 1], F[k + 1] = self.op[k].velocity * 1e3, self.op[k].force * 1e-3 end
  rep:figure { id = id .. "-envelope", caption = title .. "the operating points OP0, OP1, OP2 on the force-velocity plane",
               plot = { xlabel = "velocity [mm/s]", panels = { { ylabel = "force [kN]",
                 series = { { label = "OP0, OP1, OP2", x = v, y = F, style = "points" } } } } } }
  -- the motor's torque-speed curve with the operating points on it
  local o, r = self.rating, self.inputs
  local cx, cy, px, py = {}, {}, {}, {}
  for k = 0, 2 do px[#px + 1], py[#py + 1] = rpm(self.op[k].speed), self.op[k].torque end
  if self.architecture == "vpfs" then
    for i = 0, 100 do       -- Kloss from standstill to synchronous speed
      local n = r.n_syn * i / 100
      cx[#cx + 1], cy[#cy + 1] = rpm(n), o.M_k * core._kloss(1 - n / r.n_syn, r.s_k)
    end
  else
    local curve = r.cont or { x = { 0, 1 }, y = { 1, 1 } }
    for i, x in ipairs(curve.x) do cx[i], cy[i] = rpm(x * r.n_max), curve.y[i] * o.M_cont end
  end
  rep:figure { id = id .. "-motor", caption = title .. "the operating points on the motor's torque-speed curve",
               plot = { xlabel = "motor speed [rpm]", panels = { { ylabel = "torque [N m]", series = {
                 { label = self.architecture == "vpfs" and "Kloss, M_kipp" or "continuous rating", x = cx, y = cy },
                 { label = "OP0, OP1, OP2", x = px, y = py, style = "points" } } } } } }
  return rep
end

-- a plain copy of t's fields (a component's other parameters), refusing a constructed component
local function plain(t, what)
  if t == nil then return {} end
  if type(t) ~= "table" or t.kind ~= nil then
    fail(3, "design:actuator: '%s' takes the parameters the sizing does not set, as a plain table (not eha.%s{...})",
         what, what)
  end
  local c = {}
  for k, v in pairs(t) do c[k] = v end
  return c
end

-- a component or the actuator built from the design, its refusal raised at the script's line
-- (level 3: make <- Design:actuator <- the script)
local function make(ctor, params, what)
  local ok, c = pcall(ctor, params)
  if ok then return c end
  error("design:actuator: " .. what .. ": " .. tostring(c):gsub("^[^\n]-ehalab/design%.lua:%d+: ", ""), 3)
end

--[[
d:actuator{ ... }: the actuator of the design.  The sizing sets the
cylinder's area, the pump's displacement and leakage, the motor's rating
and the damper; the table gives the rest: fluid, load, check, reservoir,
relief (default: opening 6 % above p_max, so that holding the stall load
does not bleed through it), control (or a function of the design that
returns it: a loop gain through A and V_g), and the other parameters of
motor, pump and cylinder as plain tables (the stroke defaults to the
requirement's).
]]
function Design:actuator(extra)
  extra = extra or {}
  self.actuator_parts = extra      -- what d:with's design builds its actuator from again
  local eha = require "ehalab"
  local spec = {}
  for k, v in pairs(extra) do spec[k] = v end
  local r, o = self.inputs, self.rating
  local cyl = plain(extra.cylinder, "cylinder")
  cyl.area = self.area
  cyl.stroke = cyl.stroke or self.stroke
  spec.cylinder = make(eha.cylinder, cyl, "cylinder")
  local pump = plain(extra.pump, "pump")
  pump.displacement, pump.leak_speed, pump.leak_pressure = o.D, r.K_Lin, r.K_Lp
  local motor = plain(extra.motor, "motor")
  if self.architecture == "fpvs" then
    spec.architecture = "fpvs"
    spec.pump = make(eha.pump.linear, pump, "pump")
    if o.K_M then
      motor.k_m = motor.k_m or o.K_M
      motor.u_max = motor.u_max or r.u_bus
      motor.i_max = motor.i_max or o.M_peak / motor.k_m
    end
    spec.motor = make(eha.motor.dc, motor, "motor")
  else
    spec.architecture = "vpfs"
    spec.pump = make(eha.pump.servo, pump, "pump")
    motor.breakdown_torque, motor.breakdown_slip = o.M_k, r.s_k
    if self.motor_spec.sync_speed then motor.sync_speed = self.motor_spec.sync_speed
    else motor.supply_frequency, motor.pole_pairs = self.motor_spec.supply_frequency, self.motor_spec.pole_pairs end
    spec.motor = make(eha.motor.induction, motor, "motor")
  end
  -- a controller that depends on the design (a loop gain K_v through A and V_g): a function of it
  if type(spec.control) == "function" then spec.control = spec.control(self) end
  if r.k_by > 0 and spec.damper == nil then spec.damper = eha.damper { coefficient = r.k_by } end
  if spec.relief == nil then spec.relief = eha.valve.relief { p_open = 1.06 * r.p_max, q_nom = 2 * self.flow_max } end
  return make(eha.actuator, spec, "actuator")
end

--[[
eha.design_trade{ designs = { { name =, spec = <eha.design's table>, parts = <d:actuator's table> }, ... },
                  pressures = { "14 MPa", ... }, step = { share = 0.1, limits = { rise_time =, overshoot =,
                  settling_time =, band = } }, bode = { amplitude =, frequencies =, bound = { corner =, slope =,
                  level = } }, weight = { coefficients =, options = } (ehalab.weight.estimate's),
                  workers = 0 }
A trade study over the design pressure and the architectures (issue 11
item 11): each (design, p_max) point is sized, built and tested in a worker
process of eha.sweep; the result's rows give per point the area, the
displacement, the motor's rating and power, the weight and envelope (with
`weight`), the step's metrics against the limits and the Bode against the
bound, with verdicts.
]]
function M.trade(spec)
  local L = 2
  req_table(spec, "the trade study", L)
  known(spec, { "designs", "pressures", "step", "bode", "weight", "workers" }, "design_trade", L)
  if type(spec.designs) ~= "table" or #spec.designs == 0 then fail(L, "design: design_trade needs designs = { { name =, spec =, parts = }, ... }") end
  if type(spec.pressures) ~= "table" or #spec.pressures == 0 then fail(L, "design: design_trade needs a list of pressures") end
  local points = {}
  for _, dz in ipairs(spec.designs) do
    req_table(dz, "design_trade: a design", L)
    for _, p in ipairs(spec.pressures) do
      points[#points + 1] = { design = dz, p_max = si(p, "Pa", "design_trade: pressure", L) }
    end
  end
  local step = spec.step or { share = 0.1 }
  local bode = spec.bode
  local wt = spec.weight
  if wt ~= nil then
    if type(wt) ~= "table" or type(wt.coefficients) ~= "table" then
      fail(L, "design: design_trade: weight must be { coefficients = <ehalab.weight's>, options = { valves =, ... } }, got %s",
           type(wt) == "table" and "no coefficients table" or tostring(wt))
    end
    known(wt, { "coefficients", "options" }, "design_trade: weight", L)
  end
  local function evaluate(v)
    local pt = points[v.point]
    local dz = pt.design
    local ds = {}
    for k, x in pairs(dz.spec) do ds[k] = x end
    ds.requirements = {}
    for k, x in pairs(dz.spec.requirements) do ds.requirements[k] = x end
    ds.requirements.p_max = pt.p_max
    local d = M.design(ds)
    local out = { p_max = pt.p_max, area = d.area, displacement = d.displacement, power_op1 = d.op[1].power,
                  rating = d.architecture == "vpfs" and d.rating.M_k or d.rating.M_cont,
                  peak = d.architecture == "vpfs" and d.rating.M_k or d.rating.M_peak }
    if wt then
      local w = require("ehalab.weight").estimate(d, wt.coefficients, wt.options)
      out.mass, out.height, out.length = w.total_mass, w.envelope.height, w.envelope.length
    end
    local act = d:actuator(dz.parts)
    local half = act:spec().cylinder.stroke / 2
    local r = assert(act:step { to = (step.share or 0.1) * half, duration = step.duration or "1.5 s",
                                settling = step.limits and step.limits.band or 0.02 })
    local m = r.metrics
    out.rise_time, out.overshoot, out.settling_time = m.rise_time, m.overshoot, m.settling_time
    local ok = 1
    local lim = step.limits or {}
    local function lv(x) return x and (type(x) == "number" and x or core.units.parse(x)) end
    if lim.rise_time and not (m.rise_time <= lv(lim.rise_time)) then ok = 0 end
    if lim.overshoot and not (m.overshoot <= lv(lim.overshoot)) then ok = 0 end
    if lim.settling_time and not (m.settling_time <= lv(lim.settling_time)) then ok = 0 end
    out.step_ok = ok
    if bode then
      local b = assert(act:bode { frequencies = bode.frequencies or { from = "0.5 Hz", to = "20 Hz", n = 7 },
                                  amplitude = bode.amplitude or 0.02 * half, workers = 1 })
      out.bandwidth = b.bandwidth
      local bd = bode.bound
      if bd then
        local fc = lv(bd.corner)
        local margin = -math.huge
        for i, f in ipairs(b.frequency) do
          local lvl = f <= fc and (bd.level or 0) or (bd.level or 0) + bd.slope * math.log(f / fc, 10)
          margin = math.max(margin, b.gain_db[i] - lvl)
        end
        out.bode_margin_db = -margin
        out.bode_ok = margin <= 0 and 1 or 0
      end
    end
    return out
  end
  local index = {}
  for k = 1, #points do index[k] = k end
  local sw = core.sweep { parameters = { { name = "point", values = index } }, design = "list", workers = spec.workers,
                          progress = false, evaluate = evaluate }
  local rows = {}
  for k, pt in ipairs(points) do
    local run = sw.runs[k]
    rows[k] = { name = pt.design.name, p_max = pt.p_max, error = run.error }
    for name, x in pairs(run.outputs or {}) do rows[k][name] = x end
  end
  return { rows = rows, wall_time = sw.wall_time, workers = sw.workers }
end

return M
