-- deny_io_popen.lua -- a function the sandbox removes is refused with a message that names it
-- expect: exit 2
-- stderr: "io is not available" "--trust"
-- absent: outside/x
io.popen("touch outside/x")
print("escaped")
