#!/bin/bash
# tests/fuzz.t -- every fuzz harness of tests/fuzz/ replays its kept corpus
# (tests/fuzz/corpus/HARNESS/) once: no new fuzzing, no clang.  make check
# builds each harness with tests/fuzz/driver.c as its main and the normal
# compiler (EHALAB_BUILD/fuzz/replay_HARNESS); an input that breaks a
# harness's property aborts it, and the driver names the file.  `make fuzz`
# is what finds new inputs (with libFuzzer) and adds them to the corpora.
#
# tests/fuzz/open/HARNESS/ holds the inputs of findings still open (outside
# the harness's code): each replays as a TODO test, so prove passes while it
# fails and shows "ok ... # TODO" once it is fixed -- then it moves into the
# corpus.
. "$(dirname "$0")/lib.sh"
BUILD_DIR=${EHALAB_BUILD:-$TOP/build}
for src in "$TOP"/tests/fuzz/fuzz_*.c; do
	h=$(basename "$src" .c)
	bin=$BUILD_DIR/fuzz/replay_$h
	corpus=$TOP/tests/fuzz/corpus/$h
	if [ ! -x "$bin" ]; then
		ok 1 "$h: replay binary $bin built (make tests)"
		continue
	fi
	n=$(ls "$corpus" 2> /dev/null | wc -l)
	[ "$n" -ge 10 ]; ok $? "$h: a kept corpus of $n inputs (at least 10)"
	start=$(date +%s)
	run "$bin" "$corpus"
	ok $RC "$h: every corpus input replays without a finding"
	[ "$RC" -ne 0 ] && printf '%s\n' "$ERR" | tail -5 | sed 's/^/#   /'
	echo "# $h: $n inputs in $(( $(date +%s) - start )) s"
	for f in "$TOP"/tests/fuzz/open/"$h"/*; do
		[ -f "$f" ] || continue
		# (the subshell's own "Aborted" notice goes to /dev/null)
		( "$bin" "$f" > /dev/null 2> "$T/open.err"; echo $? > "$T/open.rc" ) 2> /dev/null
		rc=$(cat "$T/open.rc")
		why=$(grep -a -m 1 'fuzz finding' "$T/open.err" | sed 's/^fuzz finding ([^)]*): //' | cut -c1-120 | tr -c '[:print:]' ' ' | tr '#' '_')
		if [ "$rc" -eq 0 ]; then
			_n=$((_n + 1)); echo "ok $_n - $h: open finding $(basename "$f") # TODO fixed: move it to the corpus"
		else
			_n=$((_n + 1)); echo "not ok $_n - $h: open finding $(basename "$f") # TODO ${why:-status $rc}"
		fi
	done
done
done_testing
