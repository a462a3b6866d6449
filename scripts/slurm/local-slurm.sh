#!/usr/bin/env bash
# Starts a throwaway single-node Slurm (munged, slurmctld, slurmd, as root, everything in one
# temporary folder), submits a sweep as a job array of N shards with scripts/slurm/sweep.sbatch,
# waits for it, and stops the daemons. Used by tests/sweep to check the job array for real.
#
#   bash scripts/slurm/local-slurm.sh CRAWLERLAB GRID.toml DIR N
#
# Exit codes: 0 the array ran (DIR holds the sweep), 77 Slurm cannot run here (the reason is the
# last line on stdout, starting with "SKIP:"), anything else a failure. Each step up to the job's
# start is bounded: within CRAWLERLAB_SLURM_START_SECONDS (30) of starting, the daemons answer,
# the node is registered and the job runs, or the script skips naming the step that did not.
# The job itself then has CRAWLERLAB_SLURM_RUN_SECONDS (240) to finish, or the script fails.
set -uo pipefail
EXE=${1:?crawlerlab executable} GRID=${2:?grid file} DIR=${3:?sweep folder} N=${4:-2}
HERE=$(cd "$(dirname "$0")" && pwd)
START_BUDGET=${CRAWLERLAB_SLURM_START_SECONDS:-30}
RUN_BUDGET=${CRAWLERLAB_SLURM_RUN_SECONDS:-240}
DEADLINE=$((SECONDS + START_BUDGET))
# A client call that cannot reach a daemon retries for MessageTimeout; each is cut short here.
CLIENT="timeout 5"
skip() { echo "SKIP: $*"; exit 77; }

[ "$(id -u)" = 0 ] || skip "needs root to start munged, slurmctld and slurmd"
for b in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol scancel timeout; do
  command -v "$b" >/dev/null || skip "$b not installed (apt-get install slurm-wlm munge)"
done
# slurmd tracks a job's processes through /proc (proctrack/linuxproc); a bare chroot lacks it.
[ -r /proc/self/stat ] || skip "/proc is not mounted (slurmd needs it to track jobs)"

T=$(mktemp -d "${TMPDIR:-/tmp}/crawlerlab-slurm.XXXXXX")
PIDS=()
JOB=
cleanup() {
  [ -z "$JOB" ] || $CLIENT scancel "$JOB" 2>/dev/null
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null; done
  sleep 0.5
  for p in "${PIDS[@]}"; do kill -9 "$p" 2>/dev/null; done
  [ -n "${KEEP_SLURM_TMP:-}" ] || rm -rf "$T"
}
trap cleanup EXIT
# A test's timeout must not leave daemons behind either.
trap 'exit 124' INT TERM
time_left() { [ "$SECONDS" -lt "$DEADLINE" ]; }
last_line() { tail -q -n 1 "$@" 2>/dev/null | tr -s '\n' ' '; }
# A daemon's first error says why it stopped; its last line only that it did.
why_exited() { grep -h -m 1 'error:' "$@" 2>/dev/null | head -n 1 | grep . || last_line "$@"; }
logs() {
  echo "--- slurmctld"; tail -n 5 "$T/log/slurmctld.log" "$T/log/slurmctld.out" 2>/dev/null
  echo "--- slurmd"; tail -n 5 "$T/log/slurmd.log" "$T/log/slurmd.out" 2>/dev/null
}
mkdir -p "$T/munge" "$T/state" "$T/spool" "$T/log"
chmod 700 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
SOCKET="$T/munge/socket"

# munged forks into the background once it is ready; a hang is cut short.
timeout 10 munged --force --key-file="$T/munge/munge.key" --socket="$SOCKET" --pid-file="$T/munge/munged.pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/munge/seed" >"$T/log/munged.out" 2>&1 \
  || skip "munged does not start: $(last_line "$T/log/munged.log" "$T/log/munged.out")"
PIDS+=("$(cat "$T/munge/munged.pid")")
$CLIENT munge -n -S "$SOCKET" 2>"$T/log/munge.err" | $CLIENT unmunge -S "$SOCKET" >/dev/null 2>>"$T/log/munge.err" \
  || skip "munged runs, but a credential does not round-trip: $(last_line "$T/log/munge.err")"

# The host's own name: slurmd finds its node by it. Its address is given, not looked up: a fresh
# root may have no /etc/hosts entry for it, and a name server that does not answer costs seconds
# a lookup.
HOST=$(uname -n | cut -d. -f1)
CPUS=$(nproc)
export SLURM_CONF="$T/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=crawlerlab
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SOCKET
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
SlurmctldPort=$((20000 + RANDOM % 20000))
SlurmdPort=$((40000 + RANDOM % 20000))
MessageTimeout=3
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SwitchType=switch/none
NodeName=$HOST NodeAddr=127.0.0.1 NodeHostname=$HOST CPUs=$CPUS State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -D >"$T/log/slurmctld.out" 2>&1 &
CTLD=$!
PIDS+=("$CTLD")
until $CLIENT scontrol ping 2>/dev/null | grep -q "is UP"; do
  kill -0 "$CTLD" 2>/dev/null || { logs; skip "slurmctld exits at start: $(why_exited "$T/log/slurmctld.log" "$T/log/slurmctld.out")"; }
  time_left || { logs; skip "slurmctld does not answer within ${START_BUDGET} s (logs above)"; }
  sleep 0.2
done

slurmd -D -N "$HOST" >"$T/log/slurmd.out" 2>&1 &
SLURMD=$!
PIDS+=("$SLURMD")
state=
until [ "$state" = idle ]; do
  kill -0 "$SLURMD" 2>/dev/null || { logs; skip "slurmd exits at start: $(why_exited "$T/log/slurmd.log" "$T/log/slurmd.out")"; }
  if ! time_left; then
    logs
    reason=$($CLIENT scontrol show node "$HOST" 2>/dev/null | grep -o 'Reason=.*')
    skip "the node does not register as idle within ${START_BUDGET} s (state '${state:-none}'${reason:+, $reason}; logs above)"
  fi
  sleep 0.2
  state=$($CLIENT sinfo -h -o %t 2>/dev/null | head -n 1)
done

mkdir -p "$DIR"
JOB=$($CLIENT sbatch --parsable --array=0-$((N - 1)) --output="$DIR/slurm-%A_%a.log" \
  --export=ALL,CRAWLERLAB="$EXE" "$HERE/sweep.sbatch" "$GRID" "$DIR" 2>"$T/log/sbatch.err")
JOB=${JOB%%;*}
[ -n "$JOB" ] || { logs; skip "sbatch does not submit the array: $(last_line "$T/log/sbatch.err")"; }
# Started: some element is past PENDING (or all are done already).
while $CLIENT squeue -h -j "$JOB" -o %T 2>/dev/null | grep -q . &&
  ! $CLIENT squeue -h -j "$JOB" -o %T 2>/dev/null | grep -qv PENDING; do
  if ! time_left; then
    reason=$($CLIENT squeue -h -j "$JOB" -o %r 2>/dev/null | head -n 1)
    logs
    skip "job $JOB does not start within ${START_BUDGET} s (pending: ${reason:-no reason given}; logs above)"
  fi
  sleep 0.2
done

# Running: from here on a job that does not end is a failure, not a reason to skip.
END=$((SECONDS + RUN_BUDGET))
while $CLIENT squeue -h -j "$JOB" -t PENDING,CONFIGURING,RUNNING,SUSPENDED,COMPLETING -o %T 2>/dev/null | grep -q .; do
  if [ "$SECONDS" -ge "$END" ]; then
    logs
    cat "$DIR"/slurm-*.log 2>/dev/null
    echo "job $JOB does not end within ${RUN_BUDGET} s" >&2
    exit 1
  fi
  sleep 0.2
done
cat "$DIR"/slurm-*.log 2>/dev/null
# Each element's end, as the controller keeps it for MinJobAge (300 s) after the job ends.
states=$($CLIENT scontrol -o show job "$JOB" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort | uniq -c)
echo "$states"
[ -n "$states" ] && ! grep -qv 'JobState=COMPLETED' <<<"$states"
