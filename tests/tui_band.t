#!/bin/bash
# The Step screen draws Frischemeier's step band (Fig 4 a) when the script's
# step requirement gives rise and overshoot limits: the edges in the legend,
# the limits in the side panel, and nothing of the kind without them.
# Driven through a private tmux server, as tests/tui_screens.t.
. "$(dirname "$0")/lib.sh"

if ! command -v tmux >/dev/null 2>&1; then
	echo "1..0 # SKIP tmux is not installed"
	exit 0
fi

SOCK="ehalab-band-$$"
tm() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'tm kill-server 2>/dev/null; rm -rf "$T"' EXIT
screen() { tm capture-pane -p -t w 2>/dev/null; }
wait_for() {
	local want=$1 limit=${2:-15} i=0
	while [ "$i" -lt $((limit * 10)) ]; do
		case "$(screen)" in *"$want"*) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}

cp "$TOP"/examples/*.lua "$T/"
cat > "$T/banded.lua" <<'LUA'
local sm = require "frischemeier_eha_sm"
return { actuator = sm.actuator, requirements = { step = { to = "5 mm", duration = "1 s", settling = "0.4 s",
                                                           band = 0.05, rise = "0.22 s", overshoot = 2 } } }
LUA
cd "$T" || exit 1
tm new-session -d -s w -x 100 -y 32 "LANG=C.UTF-8 LC_ALL=C.UTF-8 NO_COLOR=1 '$EHALAB' --out '$T' tui banded.lua; sleep 30"
wait_for "Step" 10; ok $? "the workbench opens on the banded script"
tm send-keys -t w r
wait_for "run done" 30; ok $? "the step test runs to its end"
S=$(screen)
like "$S" "band edges" "the legend names the band's edges"
like "$S" "rise <= 0.220 s" "the panel shows the rise limit"
like "$S" "overshoot <= 2 %" "the panel shows the overshoot limit"
like "$S" "settling <= 0.400 s" "the panel shows the settling limit"
# without rise and overshoot: no edges (a second window of the same server)
tm new-window -d -t w -n plain "LANG=C.UTF-8 LC_ALL=C.UTF-8 NO_COLOR=1 '$EHALAB' --out '$T' tui frischemeier_eha_sm.lua; sleep 30"
plain() { tm capture-pane -p -t w:plain 2>/dev/null; }
i=0; until plain | grep -q "Step" || [ "$i" -ge 100 ]; do sleep 0.1; i=$((i + 1)); done
plain | grep -q "Step"; ok $? "the plain example opens"
tm send-keys -t w:plain r
i=0; until plain | grep -q "run done" || [ "$i" -ge 300 ]; do sleep 0.1; i=$((i + 1)); done
plain | grep -q "run done"; ok $? "its step test runs to its end"
unlike "$(plain)" "band edges" "without rise and overshoot limits the edges are not drawn"
done_testing
