# tests/hostile/wb.sh -- sourced by the workbench cases (workbench/*.sh): the
# workbench in a private tmux server (its own socket, no config), a detached
# session of a fixed size, as tests/tui.t drives it.
#   wb_start [-s WxH] [ENV=VALUE | !ENV ...] -- ARGS...   start `$EHALAB --out $OUT ARGS`
#                          (!ENV: unset it; TERM is xterm-256color, the locale C.UTF-8 unless set)
#   wb_keys KEYS...        tmux send-keys (named keys: Enter, Escape, C-c, F5)
#   wb_type TEXT           the text typed literally
#   wb_wait TEXT [SEC]     0 once TEXT is on the screen (default 10 s), else 1
#   wb_screen              print the screen (also the scroll-back)
#   wb_exit_status         the workbench's exit status once it ended ("" before)
# When the workbench ends the pane shows WB-ENDED; the server is killed when
# the snippet exits.  The case's own stdout is what its `stdout:` lines see:
# print the screen (wb_screen) or a verdict.
WB_SOCK=ehalab-hostile-$$
wb_tm() { tmux -L "$WB_SOCK" -f /dev/null "$@"; }
trap 'wb_tm kill-server > /dev/null 2>&1' EXIT INT TERM
wb_start() {
	local size=100x30 envs="" unsets=""
	if [ "$1" = -s ]; then size=$2; shift 2; fi
	while [ "$1" != "--" ]; do
		case "$1" in
		!*) unsets="$unsets -u ${1#!}" ;;
		*) envs="$envs $1" ;;
		esac
		shift
	done
	shift
	local base="TERM=xterm-256color LANG=C.UTF-8 LC_ALL=C.UTF-8"
	case "$unsets" in *"-u TERM"*) base="LANG=C.UTF-8 LC_ALL=C.UTF-8" ;; esac
	wb_tm new-session -d -s wb -x "${size%x*}" -y "${size#*x}" \
		"env -u DISPLAY -u WAYLAND_DISPLAY $unsets $base $envs $EHALAB --out '$OUT' $*; echo \$? > '$OUT/.wb_exit'; echo WB-ENDED; exec sleep 600"
}
wb_keys() { wb_tm send-keys -t wb "$@"; }
wb_type() { wb_tm send-keys -t wb -l "$1"; }
wb_screen() { wb_tm capture-pane -p -t wb -S -100 2> /dev/null; }
wb_wait() {
	local i=0 limit=$((${2:-10} * 10))
	while [ "$i" -lt "$limit" ]; do
		case "$(wb_screen)" in *"$1"*) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
wb_exit_status() { cat "$OUT/.wb_exit" 2> /dev/null; }
