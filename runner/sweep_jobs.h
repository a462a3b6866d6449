// A sweep's runs trained on this machine, each in a child process of its own, up to `--jobs`
// at once: a crash loses that run only, and each run's peak memory is its own.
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
  std::function<void(int run)> on_start;                 // a run was handed out
  std::function<void(int run, const RunOutcome&)> on_outcome;
};

// Trains the runs `order` (indices into g.runs, in that order) with up to `jobs` runs at once,
// each in a child process of its own (a crash loses that run only; its peak memory is its own).
// A run another invocation holds is retried after the others, waiting for its lock. Returns
// false when stopped by should_stop.
bool run_sweep_local(const std::filesystem::path& dir, const SweepGrid& g, const std::vector<int>& order, int jobs,
                     const SweepHooks& hooks);

}  // namespace crawlerlab
