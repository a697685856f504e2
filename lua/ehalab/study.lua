-- ehalab.study: studies built from the actuator's own (C) studies.
--   eha.mission(act, { segments = {...}, levels = {...}, source = ... })
-- See ehalab-lua(7), MISSION PROFILES.
local core = require "ehalab.core"

local M = {}

local SHARE_TOL = 1e-6

-- raised from the study function itself: level 3 is the script's line
-- (eha.mission tail-calls it)
local function fail(fmt, ...) error(string.format(fmt, ...), 3) end

local function keys_of(t)
  local k = {}
  for name in pairs(t) do k[#k + 1] = tostring(name) end
  table.sort(k)
  return table.concat(k, ", ")
end

-- nil, or the message naming an unknown field of t
local function unknown_key(t, known, what)
  for k in pairs(t) do
    if not known[k] then
      local list = {}
      for name in pairs(known) do list[#list + 1] = name end
      table.sort(list)
      return string.format("mission: %s: unknown field '%s' (known: %s)", what, tostring(k), table.concat(list, ", "))
    end
  end
end

-- a share: a fraction (0.221) or a percentage ("22.1 %"); nil and the message when it is neither
local function share_of(v, what)
  local s
  if type(v) == "number" then s = v
  elseif type(v) == "string" then
    local ok, x = pcall(core.units.si, v, "%")
    if not ok then
      return nil, string.format("mission: %s: share '%s' is not a fraction or a percentage (e.g. 0.221 or \"22.1 %%\")", what, v)
    end
    s = x
  else
    return nil, string.format("mission: %s: 'share' is required (a fraction such as 0.221, or \"22.1 %%\")", what)
  end
  if not (s >= 0 and s <= 1) then return nil, string.format("mission: %s: share %g is out of range (accepted: 0 .. 1)", what, s) end
  return s
end

local segment_known = { id = true, name = true, share = true, load = true, speed = true }
local mission_known = { segments = true, levels = true, source = true, settle = true, periods = true, samples = true,
                        holding = true, workers = true, rtol = true }
local speed_known = { amplitude = true, frequency = true, hold = true }

--[[
eha.mission(act, spec): the average efficiency and loss breakdown of an
actuator over a mission profile (Yang 2024 Table 20).

  spec.segments  { { id =, name =, share =, load = <level>, speed = <level> }, ... }
                 the shares (fractions, or "22.1 %") sum to 1
  spec.levels    { load = { <name> = force, ... },
                   speed = { <name> = { amplitude =, frequency = } | "hold", ... } }
                 a speed level is the sine of a load-spectrum test (the
                 command's amplitude and frequency; the load's amplitude is
                 the load level, in phase with the velocity); "hold" makes
                 the segment a load-holding run at the load level's force
  spec.source    the source's efficiency (act:load_spectrum's `source`)
  settle, periods, samples, rtol, workers: passed to act:load_spectrum;
  holding = { ramp =, hold =, window = }: passed to act:holding

Each distinct (speed, load) pair runs once.  The mission's means are the
share-weighted means of the segments' means: input = sum share_i input_i,
the same for the output and every loss term, and efficiency = output /
input (the energy ratio over the mission, not the mean of the segments'
efficiencies).
]]
function M.mission(act, spec)
  if type(spec) ~= "table" then fail("mission: expected a table { segments = ..., levels = ... }, got a %s", type(spec)) end
  local why = unknown_key(spec, mission_known, "options")
  if why then fail("%s", why) end
  local segs, levels = spec.segments, spec.levels
  if type(segs) ~= "table" or #segs == 0 then fail("mission: 'segments' must be a non-empty list of segments") end
  if type(levels) ~= "table" or type(levels.load) ~= "table" or type(levels.speed) ~= "table" then
    fail("mission: 'levels' must be { load = { name = force, ... }, speed = { name = { amplitude =, frequency = } | \"hold\", ... } }")
  end
  why = unknown_key(levels, { load = true, speed = true }, "levels")
  if why then fail("%s", why) end
  local total, parts = 0, {}
  local conditions, forces, runs, info = {}, {}, {}, {}
  for i, s in ipairs(segs) do
    local what = string.format("segment %d%s", i, type(s) == "table" and s.id and (" (" .. tostring(s.id) .. ")") or "")
    if type(s) ~= "table" then fail("mission: %s must be a table, got a %s", what, type(s)) end
    why = unknown_key(s, segment_known, what)
    if why then fail("%s", why) end
    local share, bad_share = share_of(s.share, what)
    if not share then fail("%s", bad_share) end
    total = total + share
    parts[#parts + 1] = string.format("%s %.4g", tostring(s.id or i), share)
    local F = levels.load[s.load]
    if F == nil then fail("mission: %s: load level '%s' is not one of levels.load (%s)", what, tostring(s.load), keys_of(levels.load)) end
    local ok, force = pcall(core.units.si, F, "N")
    if not ok then fail("mission: levels.load.%s: %s", tostring(s.load), tostring(force)) end
    local sp = levels.speed[s.speed]
    if sp == nil then fail("mission: %s: speed level '%s' is not one of levels.speed (%s)", what, tostring(s.speed), keys_of(levels.speed)) end
    local key = tostring(s.speed) .. "|" .. tostring(s.load)
    if sp == "hold" or (type(sp) == "table" and sp.hold) then
      if not runs[key] then
        forces[#forces + 1] = force
        runs[key] = { hold = #forces }
      end
    elseif type(sp) == "table" then
      why = unknown_key(sp, speed_known, "levels.speed." .. tostring(s.speed))
      if why then fail("%s", why) end
      if sp.amplitude == nil or sp.frequency == nil then
        fail("mission: levels.speed.%s needs 'amplitude' and 'frequency' (the command's sine), or is \"hold\"", tostring(s.speed))
      end
      if not runs[key] then
        conditions[#conditions + 1] = { id = key, amplitude = sp.amplitude, frequency = sp.frequency, load = force }
        runs[key] = { spectrum = #conditions }
      end
    else
      fail("mission: levels.speed.%s must be { amplitude =, frequency = } or \"hold\", got %s", tostring(s.speed), tostring(sp))
    end
    info[i] = { key = key, share = share, force = force }
  end
  if math.abs(total - 1) > SHARE_TOL then
    fail("mission: the segments' shares sum to %.6g, not 1 (%s)", total, table.concat(parts, " + "))
  end

  local spectra, holds = {}, {}
  if #conditions > 0 then
    spectra = act:load_spectrum { conditions = conditions, source = spec.source, settle = spec.settle,
                                  periods = spec.periods, samples = spec.samples, rtol = spec.rtol, workers = spec.workers }
  end
  if #forces > 0 then
    local h = spec.holding or {}
    holds = act:holding { forces = forces, ramp = h.ramp, hold = h.hold, window = h.window, rtol = spec.rtol,
                          workers = spec.workers }
  end
  local eta_s = 1
  if spec.source ~= nil then
    -- the same source efficiency load_spectrum read (a holding run has no source of its own)
    local probe = spectra[1]
    eta_s = probe and probe.source and probe.source.efficiency or nil
    if not eta_s then
      if type(spec.source) == "number" then eta_s = spec.source
      elseif type(spec.source) == "table" then
        eta_s = spec.source.efficiency or ((spec.source.generation or 1) * (spec.source.distribution or 1))
      end
    end
  end

  local out = { segments = {}, input = 0, output = 0, loss = 0, losses = {} }
  local failed = {}
  for i, s in ipairs(segs) do
    local my = info[i]
    local run = runs[my.key]
    local r = run.spectrum and spectra[run.spectrum] or holds[run.hold]
    local seg = { id = s.id or i, name = s.name, share = my.share, load = s.load, speed = s.speed, force = my.force,
                  holding = run.hold ~= nil, result = r.result }
    if r.error then
      seg.error = r.error
      failed[#failed + 1] = string.format("%s: %s", tostring(seg.id), r.error)
    else
      seg.input, seg.output, seg.loss, seg.losses = r.input, r.output, r.loss, r.losses
      seg.efficiency = r.input ~= 0 and r.output / r.input or 0 / 0
      seg.stages = r.stages
      out.input = out.input + my.share * r.input
      out.output = out.output + my.share * r.output
      out.loss = out.loss + my.share * r.loss
      for name, w in pairs(r.losses) do out.losses[name] = (out.losses[name] or 0) + my.share * w end
    end
    out.segments[i] = seg
  end
  if #failed > 0 then
    out.error = "segments failed: " .. table.concat(failed, "; ")
  end
  out.efficiency = out.output / out.input
  out.shares = {}
  for name, w in pairs(out.losses) do out.shares[name] = out.loss ~= 0 and w / out.loss or 0 end
  if eta_s and eta_s < 1 then
    out.source = { efficiency = eta_s, input = out.input / eta_s, loss = out.input / eta_s - out.input }
  end
  out.efficiency_with_source = out.output / (out.input / (eta_s or 1))
  return out
end

return M
