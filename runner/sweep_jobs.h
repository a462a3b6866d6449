// A sweep's runs trained on this machine in child processes, up to `--jobs` at once, each
// process one run or the seeds of one point in lanes: a crash loses that process's runs only.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "runner/sweep_run.h"
#include "store/sweep_grid.h"

namespace crawlerlab {

// What a process pool reports and asks while it runs.
struct SweepHooks {
  std::function<bool()> should_stop;                     // polled; true: checkpoint and stop
  std::function<void(const std::vector<int>& runs)> on_start;  // runs handed out to one process
  std::function<void(int run, const RunOutcome&)> on_outcome;  // a run's outcome
};

// Trains the runs `order` (indices into g.runs, in that order) with up to `jobs` child processes
// at once, each training one batch (lane_batches: the seeds of a point of one-sucker agents up
// to `lanes` together in lanes, every other run alone). A crash loses that process's runs only,
// and each process's peak memory is its runs' own. A run another invocation holds is retried
// alone after the others, waiting for its lock. Returns false when stopped by should_stop.
bool run_sweep_local(const std::filesystem::path& dir, const SweepGrid& g, const std::vector<int>& order, int jobs,
                     const SweepHooks& hooks, int lanes = 1);

}  // namespace crawlerlab
