#!/usr/bin/env bash
# Starts a throwaway single-node Slurm (munged, slurmctld, slurmd, as root, everything in one
# temporary folder), submits a sweep as a job array of N shards with scripts/slurm/sweep.sbatch,
# waits for it, and stops the daemons. Used by tests/sweep to check the job array for real.
#
#   bash scripts/slurm/local-slurm.sh CRAWLERLAB GRID.toml DIR N
#
# Exit codes: 0 the array ran (DIR holds the sweep), 77 Slurm cannot run here (the reason is the
# last line on stdout, starting with "SKIP:"), anything else a failure.
set -uo pipefail
EXE=${1:?crawlerlab executable} GRID=${2:?grid file} DIR=${3:?sweep folder} N=${4:-2}
HERE=$(cd "$(dirname "$0")" && pwd)
skip() { echo "SKIP: $*"; exit 77; }

[ "$(id -u)" = 0 ] || skip "needs root to start munged, slurmctld and slurmd"
for b in munged slurmctld slurmd sbatch sinfo; do command -v "$b" >/dev/null || skip "$b not installed (apt-get install slurm-wlm munge)"; done

T=$(mktemp -d "${TMPDIR:-/tmp}/crawlerlab-slurm.XXXXXX")
PIDS=()
cleanup() {
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null; done
  sleep 0.5
  for p in "${PIDS[@]}"; do kill -9 "$p" 2>/dev/null; done
  [ -n "${KEEP_SLURM_TMP:-}" ] || rm -rf "$T"
}
trap cleanup EXIT
# A test's timeout must not leave daemons behind either.
trap 'exit 124' INT TERM
mkdir -p "$T/munge" "$T/state" "$T/spool" "$T/log"
chmod 700 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/socket" --pid-file="$T/munge/munged.pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/munge/seed" >"$T/log/munged.out" 2>&1 \
  || skip "munged does not start: $(tail -1 "$T/log/munged.log" 2>/dev/null)"
PIDS+=("$(cat "$T/munge/munged.pid")")

HOST=$(hostname -s)
CPUS=$(nproc)
export SLURM_CONF="$T/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=crawlerlab
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/socket
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
SlurmctldPort=$((20000 + RANDOM % 20000))
SlurmdPort=$((40000 + RANDOM % 20000))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SwitchType=switch/none
NodeName=$HOST CPUs=$CPUS State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D >"$T/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D >"$T/log/slurmd.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 1 100); do
  state=$(sinfo -h -o %t 2>/dev/null | head -1)
  [ "$state" = idle ] && break
  sleep 0.2
done
if [ "$state" != idle ]; then
  echo "--- slurmctld"; tail -5 "$T/log/slurmctld.log" "$T/log/slurmctld.out" 2>/dev/null
  echo "--- slurmd"; tail -5 "$T/log/slurmd.log" "$T/log/slurmd.out" 2>/dev/null
  skip "the local Slurm node does not come up (state '${state:-none}'; logs above)"
fi

mkdir -p "$DIR"
CRAWLERLAB="$EXE" sbatch --wait --array=0-$((N - 1)) --output="$DIR/slurm-%A_%a.log" \
  --export=ALL,CRAWLERLAB="$EXE" "$HERE/sweep.sbatch" "$GRID" "$DIR"
rc=$?
cat "$DIR"/slurm-*.log
exit $rc
