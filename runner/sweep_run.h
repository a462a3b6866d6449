// One run of a sweep trained in this process: under the run's lock, resumed or restarted, its
// outcome recorded in the sweep folder (store/sweep.h). What every way of running a sweep
// (runner/sweep_jobs.h, runner/sweep_mpi.h) does with each run it is handed.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "store/sweep_grid.h"

namespace crawlerlab {

// How one attempt at a run ended.
struct RunOutcome {
  // trained here; complete already (nothing done); failed (see error); busy: another process
  // holds the run; interrupted: stopped at a checkpoint.
  enum class Result { trained, complete, failed, busy, interrupted };
  Result result = Result::failed;
  std::string error;  // for failed
};

// Trains run `r` of the sweep in `dir`, in this process, under the run's lock: skips a complete
// run, resumes or restarts a partial one, records the outcome in DIR/status. With
// `wait_for_lock` false, a run another process holds is left to it (busy). Never throws for a
// failing run: the failure is the outcome.
RunOutcome execute_sweep_run(const std::filesystem::path& dir, const SweepRun& r, bool wait_for_lock,
                             const std::function<bool()>& should_stop);
// execute_sweep_run for several runs in one process, their outcomes in the order of `runs`:
// the runs of one point train up to `lanes` at a time in lanes (store/run_folder.h,
// train_runs), each bit for bit as alone. Each trained run records this process's peak memory.
std::vector<RunOutcome> execute_sweep_runs(const std::filesystem::path& dir, const std::vector<const SweepRun*>& runs,
                                           bool wait_for_lock, const std::function<bool()>& should_stop, int lanes);
// The runs `order` (indices into g.runs) as the batches one process trains: first the runs of
// one configuration but the seed, up to `lanes` a batch, where a batch has enough of them to be
// worth lanes (TrainerLanes::members_worth_lanes); then every other run alone, in `order`.
// Keyed tables' batches are kept only where there are at least twice as many batches and runs
// as `workers` (the processes that train them side by side), or one worker.
std::vector<std::vector<int>> lane_batches(const SweepGrid& g, const std::vector<int>& order, int lanes, int workers = 1);

}  // namespace crawlerlab
