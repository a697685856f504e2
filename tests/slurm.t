#!/bin/bash
# tests/slurm.t -- scripts/sweep-slurm on a real, single-node Slurm: munged
# and a private slurmctld and slurmd, everything (key, socket, state,
# spool, logs, pid files, slurm.conf) in the test's temporary folder, no
# systemd, no cgroups.  The shards of tests/lua/sweep_shard.lua run as a
# job array, the merge job after it (--dependency=afterok), and the merged
# files must be byte for byte those of the unsharded run; a failing shard
# cancels the merge and sweep-slurm --wait fails.  Every daemon is stopped
# on the way out (trap EXIT), and every wait is bounded by `timeout`.
#
# Needs root (slurmd runs the jobs as their user, and slurmctld and slurmd
# as SlurmUser=root) and the binaries of slurm-wlm and munge, which
# scripts/deps installs (CI runs as root); skipped otherwise.
. "$(dirname "$0")/lib.sh"

skip_all() { echo "1..0 # SKIP $1"; exit 0; }
[ "$(id -u)" -eq 0 ] || skip_all "not root: a private slurmctld/slurmd needs root (CI runs as root)"
for b in munged slurmctld slurmd sbatch sinfo squeue scontrol; do
	command -v "$b" > /dev/null 2>&1 || skip_all "$b is not installed (scripts/deps installs slurm-wlm and munge)"
done

D=$T/slurm
mkdir -p "$D/state" "$D/spool" "$D/work"
pids=
stop_all() {
	local p i
	for p in $pids; do kill "$p" 2> /dev/null; done
	for p in $pids; do
		i=0
		while kill -0 "$p" 2> /dev/null && [ "$i" -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
		kill -0 "$p" 2> /dev/null && kill -KILL "$p" 2> /dev/null
	done
	rm -rf "$T"
}
trap stop_all EXIT

# the key and munged, with its socket here
dd if=/dev/urandom of="$D/munge.key" bs=1024 count=1 2> /dev/null
chmod 400 "$D/munge.key"
munged --force --foreground --key-file="$D/munge.key" --socket="$D/munge.sock" --pid-file="$D/munged.pid" \
	--log-file="$D/munged.log" --seed-file="$D/munged.seed" > "$D/munged.out" 2>&1 &
pids="$!"
timeout 10 sh -c "until [ -S '$D/munge.sock' ]; do sleep 0.1; done"
ok $? "munged started with its socket in the test folder"

host=$(hostname -s)
# ports of our own, away from a Slurm the machine may run (6817/6818)
port=$((20000 + ($$ % 5000) * 2))
cat > "$D/slurm.conf" <<EOF
ClusterName=ehalabtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$D/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=256 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$D/slurm.conf
slurmctld -D -c -f "$SLURM_CONF" > "$D/slurmctld.out" 2>&1 &
pids="$! $pids"
slurmd -D -f "$SLURM_CONF" > "$D/slurmd.out" 2>&1 &
pids="$! $pids"
timeout 30 sh -c 'until sinfo -h -o %T 2> /dev/null | grep -qx idle; do sleep 0.3; done'
rc=$?
ok $rc "slurmctld and slurmd up, the node idle (sinfo)"
if [ "$rc" -ne 0 ]; then
	sinfo 2>&1 | sed 's/^/#   /'
	tail -n 20 "$D/slurmctld.log" "$D/slurmd.log" "$D/slurmctld.out" "$D/slurmd.out" 2>&1 | sed 's/^/#   /'
	done_testing
	exit
fi

# the sweeps, unsharded, with the same absolute paths the jobs use (a failed
# run's message names the script as it was given)
cp "$TOP"/examples/*.lua "$TOP/tests/lua/sweep_shard.lua" "$D/work/"
script=$D/work/sweep_shard.lua
run timeout 60 "$EHALAB" --out "$D/whole" run "$script"
is "$RC" 0 "the unsharded sweeps run${ERR:+ ($ERR)}"

run timeout 120 env EHALAB="$EHALAB" "$TOP/scripts/sweep-slurm" --wait "$script" 3 "$D/out" --time-limit 60
is "$RC" 0 "sweep-slurm --wait: a 3-task job array and the merge job after it${ERR:+ ($ERR)}"
like "$OUT" "job array" "sweep-slurm names the job array"
for f in lhs.json lhs.csv grid.json grid.csv; do
	cmp -s "$D/whole/$f" "$D/out/$f"; ok $? "Slurm: merged $f byte for byte the unsharded sweep's"
done
for k in 1 2 3; do
	like "$(cat "$D"/out/slurm-*_"$k".out 2> /dev/null)" "shard $k/3" "array task $k ran shard $k/3"
done
like "$(cat "$D"/out/slurm-merge-*.out 2> /dev/null)" "merged 3 parts of sweep" "the merge job merged the parts"
timeout 10 sh -c 'while [ -n "$(squeue -h 2> /dev/null)" ]; do sleep 0.3; done'
ok $? "no job left in the queue"

# a shard that fails: the merge job is cancelled, --wait fails, nothing merged
cat > "$D/work/fail2.lua" <<'EOF'
local eha = require "ehalab"
local s = eha.sweep { parameters = { { name = "a", values = { 1, 2, 3, 4 } } }, progress = false,
                      evaluate = function(x) return { y = x.a } end }
assert(s:write_json("s.json"))
if s.shard and s.shard[1] == 2 then error("shard 2 fails on purpose") end
EOF
run timeout 120 env EHALAB="$EHALAB" "$TOP/scripts/sweep-slurm" --wait "$D/work/fail2.lua" 3 "$D/fail"
[ "$RC" -ne 0 ]; ok $? "a failing shard: sweep-slurm --wait fails (status $RC)"
[ ! -e "$D/fail/s.json" ]; ok $? "a failing shard: nothing merged"
like "$(cat "$D"/fail/slurm-*_2.out 2> /dev/null)" "shard 2 fails on purpose" "the failing task's log has its message"

run "$TOP/scripts/sweep-slurm" "$script" 0 "$D/bad"
like "$ERR" "sweep-slurm: N = 0 must be from 1 to 10000" "sweep-slurm: a bad N"
run "$TOP/scripts/sweep-slurm"
like "$ERR" "usage: scripts/sweep-slurm [--wait] SCRIPT N OUTDIR" "sweep-slurm: usage"
done_testing
