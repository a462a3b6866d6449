#!/usr/bin/env bash
# A crawlerlab sweep as one MPI job: rank 0 hands out the runs, longest first, to every rank
# (itself included), so a few long runs (central) and many short ones (hive) share the ranks
# as they come. One rank trains one run at a time on one core.
#
#   sbatch --ntasks=32 scripts/slurm/sweep-mpi.sbatch GRID.toml DIR
#
# Submitting it again resumes the sweep. Needs crawlerlab built with CRAWLERLAB_MPI (the
# default when an MPI is found); set CRAWLERLAB to the executable when it is not on PATH.
#SBATCH --job-name=crawlerlab-sweep-mpi
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=crawlerlab-sweep-mpi-%j.log
set -euo pipefail
GRID=${1:?usage: sbatch --ntasks=K sweep-mpi.sbatch GRID.toml DIR}
DIR=${2:?usage: sbatch --ntasks=K sweep-mpi.sbatch GRID.toml DIR}
CRAWLERLAB=${CRAWLERLAB:-crawlerlab}
# Open MPI's mpirun takes the ranks from the Slurm allocation; where the site's Slurm and MPI
# speak PMIx, `srun --mpi=pmix "$CRAWLERLAB" sweep ...` does the same.
exec mpirun "$CRAWLERLAB" sweep "$GRID" --out "$DIR"
