#!/bin/bash
# The README's workbench captures are what the workbench shows: each one is
# taken again from a real session (scripts/readme-captures --check, tmux at
# 100x32) and compared, the machine-dependent figures of the status and
# message lines (wall and solver time, frames per second, worker and step
# counts) masked.  scripts/readme-captures without --check rewrites them.
. "$(dirname "$0")/lib.sh"
if ! command -v tmux > /dev/null 2>&1; then
	echo "ok 1 # skip no tmux (the captures are taken with it)"
	echo "1..1"
	exit 0
fi
run "$TOP/scripts/readme-captures" --check "$EHALAB"
is "$RC" 0 "README.md's captures are the workbench's screens${OUT:+ (differences: $(printf '%s' "$OUT" | grep -c '^[-+] ') lines)}"
[ "$RC" -eq 0 ] || printf '%s\n' "$OUT" | head -60 | sed 's/^/# /'
done_testing
