#!/usr/bin/env bash
# A crawlerlab sweep as a Slurm job array: array element I of N trains shard I/N (a fixed
# assignment balanced by expected cost); the last element to finish writes DIR/summary.csv.
#
#   sbatch --array=0-15 scripts/slurm/sweep.sbatch GRID.toml DIR
#   crawlerlab sweep merge DIR     # the summary again, e.g. after resubmitting failed elements
#
# Resubmitting the same array resumes: complete runs are skipped, interrupted ones continue from
# their checkpoints. At the time limit Slurm sends SIGTERM, and each run checkpoints before it
# stops. Set CRAWLERLAB to the executable when it is not on PATH.
#SBATCH --job-name=crawlerlab-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=crawlerlab-sweep-%A_%a.log
set -euo pipefail
GRID=${1:?usage: sbatch --array=0-N-1 sweep.sbatch GRID.toml DIR}
DIR=${2:?usage: sbatch --array=0-N-1 sweep.sbatch GRID.toml DIR}
CRAWLERLAB=${CRAWLERLAB:-crawlerlab}
# Shards are numbered like the array: --array=0-(N-1).
I=${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-N-1}
N=${CRAWLERLAB_SHARDS:-$((SLURM_ARRAY_TASK_MAX + 1))}
exec "$CRAWLERLAB" sweep "$GRID" --out "$DIR" --shard "$I/$N" --jobs "${SLURM_CPUS_PER_TASK:-1}"
