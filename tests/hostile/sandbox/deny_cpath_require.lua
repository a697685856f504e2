-- deny_cpath_require.lua -- a C module cannot be required (cpath is empty, the C searchers gone)
-- expect: exit 2
-- stderr: "module 'socket.core' not found"
require "socket.core"
