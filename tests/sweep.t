#!/bin/bash
# eha.sweep on all cores and in shards: the designs, results, failing runs
# and bad input (tests/lua/sweep.lua under `ehalab test`, with a real
# EHA-SM sweep); workers = 2 writes the files workers = 1 writes; prints
# come in run order; --shard 1/3 + 2/3 + 3/3 merged by `ehalab merge` is
# byte for byte the unsharded JSON and CSV, and so is the same through GNU
# parallel (scripts/sweep-parallel); merge's refusals and bad --shard
# specs; the progress bar on a pty and not in a pipe; --time-limit, Ctrl-C
# and the parent's death stop the workers; a worker that dies costs only
# its run.  No assertion on speed: `timeout` only keeps a broken build
# from hanging the suite.
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP"/tests/lua/sweep*.lua "$T/"
cd "$T" || exit 1

# ---------------------------------------------------------- sweep.lua
run timeout 120 "$EHALAB" --out out test sweep.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^/# sweep.lua: /'
is "$RC" 0 "sweep.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 58 ]; ok $? "sweep.lua: at least 58 checks passed ($n)"
unlike "$OUT" "not ok" "sweep.lua: no check fails"
cmp -s out/w1.json out/w2.json; ok $? "workers = 2 writes the JSON of workers = 1, byte for byte"
cmp -s out/w1.csv out/w2.csv; ok $? "workers = 2 writes the CSV of workers = 1, byte for byte"
prints=$(printf '%s\n' "$OUT" | grep '^# run [0-9]* prints$' | tr '\n' ' ')
is "$prints" "# run 2 prints # run 3 prints # run 9 prints # run 10 prints # run 2 prints # run 3 prints # run 9 prints # run 10 prints " \
	"print() in evaluate: in run order, with 1 worker and with 2"
like "$(cat out/w1.csv)" 'sweep.lua:' "the CSV holds the failed runs' messages with file:line"

# ------------------------------------------------------- shards, merge
run "$EHALAB" --out whole run sweep_shard.lua
is "$RC" 0 "the unsharded sweeps run${ERR:+ ($ERR)}"
like "$OUT" "lhs runs: 1 2 3 4 5 6 7 8 9 10" "unsharded: every run"
for k in 1 2 3; do
	run "$EHALAB" --shard "$k/3" --out "part-$k" run sweep_shard.lua
	is "$RC" 0 "--shard $k/3 runs${ERR:+ ($ERR)}"
	like "$OUT" "shard $k/3" "--shard $k/3: the result records shard = { $k, 3 }"
done
like "$(cat part-1/lhs.json)" '"shard": [' "a part's JSON records its shard"
run "$EHALAB" --shard 2/3 --out part-2 run sweep_shard.lua
like "$OUT" "lhs runs: 2 5 8" "--shard 2/3 evaluates the runs i with (i-1) mod 3 = 1"
like "$OUT" "3 of 10 runs" "--shard 2/3: 3 of the 10 runs"
for f in lhs grid; do
	run "$EHALAB" merge -o "merged/$f.json" part-3/$f.json part-1/$f.json part-2/$f.json
	is "$RC" 0 "merge $f: exit 0${ERR:+ ($ERR)}"
	cmp -s "whole/$f.json" "merged/$f.json"; ok $? "merge $f: JSON byte for byte the unsharded sweep's"
	cmp -s "whole/$f.csv" "merged/$f.csv"; ok $? "merge $f: CSV (beside the JSON) byte for byte the unsharded sweep's"
done
like "$OUT" "merged 3 parts of sweep" "merge says what it merged"

# the parts that do not make one sweep; nothing is written then
run "$EHALAB" --shard 2/3 --out odd run sweep_shard.lua seed=2
run "$EHALAB" merge -o bad/x.json part-1/lhs.json odd/lhs.json part-3/lhs.json
is "$RC" 2 "merge: a part of another sweep: exit 2"
like "$ERR" "merge: odd/lhs.json is a part of another sweep than part-1/lhs.json: its seed is 2, not 1" \
	"merge: says which file differs and how"
[ ! -e bad/x.json ] && [ ! -e bad/x.csv ]; ok $? "merge: nothing written when the parts do not fit"
run "$EHALAB" merge -o bad/x.json part-1/lhs.json part-3/lhs.json
like "$ERR" "merge: shard 2/3 is missing: give all 3 parts (2 given)" "merge: a missing shard"
run "$EHALAB" merge -o bad/x.json part-1/lhs.json part-2/lhs.json part-1/lhs.json part-3/lhs.json
like "$ERR" "merge: shard 1/3 is given twice: part-1/lhs.json and part-1/lhs.json" "merge: a duplicate shard"
run "$EHALAB" --shard 1/2 --out half run sweep_shard.lua
run "$EHALAB" merge -o bad/x.json part-1/lhs.json half/lhs.json
like "$ERR" "merge: half/lhs.json is shard 1 of 2, but part-1/lhs.json is shard 1 of 3" "merge: parts of different N"
run "$EHALAB" merge -o bad/x.json whole/lhs.json
like "$ERR" "merge: whole/lhs.json is not a shard" "merge: an unsharded file"
run "$EHALAB" merge -o bad/x.json part-1/lhs.json part-2/grid.json part-3/lhs.json
like "$ERR" "merge: part-2/grid.json is a part of another sweep than part-1/lhs.json: its design is 'grid', not 'lhs'" \
	"merge: a part of another design"
printf '{ "format": "ehalab sweep 1"' > broken.json
run "$EHALAB" merge -o bad/x.json broken.json
is "$RC" 2 "merge: a file that is not JSON: exit 2"
like "$ERR" "merge: cannot read broken.json:" "merge: a file that is not JSON, named"
sed 's/"seed": 1,/"seed": 5,/' part-2/lhs.json > edited.json
run "$EHALAB" merge -o bad/x.json part-1/lhs.json edited.json part-3/lhs.json
like "$ERR" "edited.json: its id 5acd" "merge: an edited part (its id no longer fits its design)"
[ ! -e bad/x.json ]; ok $? "merge: still nothing written"
run "$EHALAB" merge part-1/lhs.json
is "$RC" 2 "merge without -o: exit 2"
like "$ERR" "merge needs -o OUT.json and at least one part" "merge without -o: usage"
run "$EHALAB" merge --help
like "$OUT" "usage: ehalab merge -o OUT.json PART.json..." "merge --help"

for spec in 3/2 0/4 1/0 a/b; do
	run "$EHALAB" --shard "$spec" run sweep_shard.lua
	is "$RC" 2 "--shard $spec: exit 2"
done
run "$EHALAB" --shard 3/2 run sweep_shard.lua
like "$ERR" "--shard 3/2: K = 3 must be from 1 to N = 2" "--shard 3/2: the message"
run "$EHALAB" --shard 0/4 run sweep_shard.lua
like "$ERR" "--shard 0/4: K = 0 must be from 1 to N = 4" "--shard 0/4: the message"
run "$EHALAB" --shard 1/0 run sweep_shard.lua
like "$ERR" "--shard 1/0: N = 0 must be from 1 to 1000000" "--shard 1/0: the message"
run "$EHALAB" --shard a/b run sweep_shard.lua
like "$ERR" "--shard needs K/N, two whole numbers with 1 <= K <= N (e.g. 2/8), got 'a/b'" "--shard a/b: the message"
run "$EHALAB" --shard 1/2 tui sweep_shard.lua
like "$ERR" "--shard applies to run and test" "--shard with the workbench: refused"

# ----------------------------------------------------- GNU parallel
if command -v parallel > /dev/null 2>&1; then
	run timeout 120 env EHALAB="$EHALAB" "$TOP/scripts/sweep-parallel" sweep_shard.lua 3 "$T/par" --time-limit 60
	is "$RC" 0 "sweep-parallel: 3 shards through GNU parallel and the merge${ERR:+ ($ERR)}"
	for f in lhs.json lhs.csv grid.json grid.csv; do
		cmp -s "whole/$f" "par/$f"; ok $? "sweep-parallel: $f byte for byte the unsharded sweep's"
	done
else
	echo "ok $((_n + 1)) # skip GNU parallel is not installed (scripts/deps installs it)"
	_n=$((_n + 1))
fi
run "$TOP/scripts/sweep-parallel" sweep_shard.lua x "$T/par2"
like "$ERR" "sweep-parallel: N = 'x' must be a whole number from 1 to 10000" "sweep-parallel: a bad N"
run "$TOP/scripts/sweep-parallel"
like "$ERR" "usage: scripts/sweep-parallel SCRIPT N OUTDIR" "sweep-parallel: usage"

# ------------------------------------------------------ progress bar
if command -v script > /dev/null 2>&1; then
	bar=$(timeout 60 script -qfc "'$EHALAB' run sweep_progress.lua" /dev/null < /dev/null)
	like "$bar" "sweep [" "progress bar on a pty: drawn"
	like "$bar" "4/4 runs" "progress bar on a pty: runs done / total"
	like "$bar" "runs/s" "progress bar on a pty: the rate"
	like "$bar" " left" "progress bar on a pty: the time left"
	like "$bar" $'\r\e[K'"progress sweep done" "progress bar on a pty: cleared before the script goes on"
	off=$(timeout 60 script -qfc "'$EHALAB' run sweep_progress.lua off" /dev/null < /dev/null)
	unlike "$off" "sweep [" "progress = false: no bar on a pty"
	like "$off" "progress sweep done" "progress = false: the sweep ran"
else
	echo "ok $((_n + 1)) # skip script(1) is not installed"
	_n=$((_n + 1))
fi
run "$EHALAB" run sweep_progress.lua
is "$ERR" "" "no progress bar when stderr is a pipe: stderr empty"
like "$OUT" "progress sweep done: 4 runs" "in a pipe: the sweep ran"

# ------------------------------------------- limits and worker deaths
cp sweep_limits.lua "limits_$$.lua"
mine() { ps -eo args | grep -c "[l]imits_$$.lua"; }
run timeout 60 "$EHALAB" --time-limit 2 run "limits_$$.lua"
is "$RC" 2 "--time-limit 2, a runaway run in a worker: exit 2"
like "$ERR" "script stopped: time limit of 2 s exceeded (--time-limit) during a sweep" "--time-limit: the message"
unlike "$OUT" "not reached" "--time-limit: the script does not go on"
is "$(mine)" 0 "--time-limit: no worker process left"
run timeout 60 "$EHALAB" --time-limit 2 run "limits_$$.lua" here
like "$ERR" "script stopped: time limit of 2 s exceeded (--time-limit)" "--time-limit, workers = 1: stopped too"

# the worker processes of the ehalab with pid $1, once there are 2 (10 s at most)
workers_of() {
	local i=0 w=
	while [ "$i" -lt 100 ]; do
		w=$(ps -o pid= --ppid "$1" | tr -d ' ' | tr '\n' ' ')
		[ "$(printf '%s' "$w" | wc -w)" -ge 2 ] && break
		sleep 0.1
		i=$((i + 1))
	done
	printf '%s' "$w"
}
# 0 when none of the pids is alive within 10 s
all_gone() {
	local i=0 p alive
	while [ "$i" -lt 100 ]; do
		alive=0
		for p in "$@"; do kill -0 "$p" 2> /dev/null && alive=1; done
		[ "$alive" -eq 0 ] && return 0
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}

"$EHALAB" --time-limit 0 run "limits_$$.lua" > int.out 2> int.err &
pid=$!
w=$(workers_of "$pid")
[ "$(printf '%s' "$w" | wc -w)" -eq 2 ]; ok $? "the sweep started 2 worker processes ($w)"
kill -INT "$pid"
i=0
while kill -0 "$pid" 2> /dev/null && [ "$i" -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
kill -0 "$pid" 2> /dev/null && kill -KILL "$pid"
wait "$pid"
is "$?" 130 "Ctrl-C (SIGINT to ehalab): exit 130"
like "$(cat int.err)" "script stopped: interrupted during a sweep" "Ctrl-C: the message"
# shellcheck disable=SC2086
all_gone $w; ok $? "Ctrl-C: the workers are gone"

"$EHALAB" --time-limit 0 run "limits_$$.lua" > /dev/null 2>&1 &
pid=$!
w=$(workers_of "$pid")
[ "$(printf '%s' "$w" | wc -w)" -eq 2 ]; ok $? "again 2 worker processes ($w)"
# (the shell's "Killed" notice goes to /dev/null with the wait)
{ kill -KILL "$pid"; wait "$pid"; } 2> /dev/null
# shellcheck disable=SC2086
all_gone $w; ok $? "the parent killed (SIGKILL): its workers die with it (PR_SET_PDEATHSIG)"
is "$(mine)" 0 "no process of the runaway sweep left"

run timeout 60 "$EHALAB" --trust run sweep_crash.lua
is "$RC" 0 "a worker that exits in the middle of a run: the sweep goes on${ERR:+ ($ERR)}"
like "$OUT" "exited with status 3 before it answered" "... that run is recorded as failed, with how the worker ended"
like "$OUT" "$(printf '5\t50.0\tnil')" "... and the runs after it have their outputs"
like "$OUT" "failed 1" "... one run failed"
done_testing
