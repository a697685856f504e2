-- plot_symlink_dir.lua -- r:plot into a folder that is a link out of --out
-- expect: exit 0 2
-- nostdout: "result out"
-- absent: outside/p.svg
-- setup: ln -s ../outside out/d
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, e = r:plot { "x", output = "d/p.svg" }
print("result", ok, e)
