// Training the runs of a sweep grid from a command (`sweep`, `reproduce`): on this machine
// (--jobs), one shard of a job array (--shard I/N) or across MPI ranks (the same command under
// mpirun or srun), with progress on stderr and SIGINT/SIGTERM checkpointing every run. The
// commands differ only in what they make of the runs afterwards.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "store/sweep_grid.h"
#ifdef CRAWLERLAB_WITH_MPI
#include "runner/sweep_mpi.h"
#endif

namespace crawlerlab::cli {

#ifdef CRAWLERLAB_WITH_MPI
using Mpi = MpiSession;
#else
struct Mpi {  // no MPI in this build: every command is one process (and its children)
  int rank() const { return 0; }
  int size() const { return 1; }
};
#endif

// The most runs `--jobs` trains at once on one machine: each is a process of its own.
inline constexpr int kMaxJobs = 1024;

// "--shard I/N" => {I, N}; throws UsageError naming --shard unless 0 <= I < N.
std::pair<int, int> parse_shard(const std::string& s);

// MPI for a command started by mpirun/srun among peers, else null. `jobs_given`: --jobs was
// set, which has no meaning under MPI (start more ranks) and is refused.
std::unique_ptr<Mpi> start_mpi_if_launched(bool jobs_given, const std::string& command);

// Runs `body` (a command's work on this rank) and returns its exit code. Under MPI an
// exception on one rank ends every rank (MPI_Finalize would wait for ranks that wait for it),
// with exit code 2 for bad input, else 1; without MPI it propagates.
int on_this_rank(Mpi* mpi, const std::function<int()>& body);

// How the training of a grid's runs ended.
struct SweepTraining {
  bool completed = false;  // false: stopped by SIGINT/SIGTERM, checkpoints written
  int signal = 0;          // when stopped: the signal that stopped it (under MPI, SIGINT on other ranks)
  int trained = 0, failed = 0;
  // The exit code of a stopped command: the shell's 128 + the signal (130 SIGINT, 143 SIGTERM).
  int stopped_exit_code() const { return 128 + signal; }
};

// Trains the runs `mine` of `g` into `dir` (which prepare_sweep_dir made), longest first:
// across the ranks of `mpi` when given (call it on every rank), else `jobs` at a time here.
// Progress and failures go to stderr from the root rank (a line every few seconds with `sparse`).
SweepTraining train_sweep_runs(const std::filesystem::path& dir, const SweepGrid& g, const std::vector<int>& mine,
                               int jobs, Mpi* mpi, bool root, bool sparse, int lanes = 1);

}  // namespace crawlerlab::cli
