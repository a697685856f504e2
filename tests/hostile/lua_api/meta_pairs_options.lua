-- meta_pairs_options.lua -- step options with a __pairs that hides a key
-- expect: exit 2
-- stderr: "metatable" "__pairs"
local eha = require "ehalab"
local act = require "act" ()
local o = setmetatable({ to = "1 mm", durashun = 1 }, { __pairs = function(t) return next, {}, nil end })
local r = act:step(o)
