#!/bin/bash
# Issue 7's physics through `ehalab test`: the procedures of
# tests/lua/physics.lua, run beside the examples they load; the TAP they
# print is this test's.
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/physics.lua" "$T/"
cd "$T" && exec "$EHALAB" test physics.lua
