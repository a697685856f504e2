-- c_find_argerror.lua -- argument errors of the wrapped functions read as before
-- expect: exit 2
-- stderr: "bad argument #1 to 'find'"
string.find(nil, "x")
