// Running a sweep grid (store/sweep_grid.h) into a folder, and its summary. Every run is an
// ordinary run folder; what the sweep adds beside them is bookkeeping that any number of
// processes, on any number of machines sharing the folder, can use at once:
//
//   DIR/.crawlerlab-sweep    the marker of a sweep folder (store/folder_kind.h)
//   DIR/.lock                flock()ed while a process writes grid.toml or the summaries
//   DIR/grid.toml            the grid as last given (what `sweep merge DIR` reads)
//   DIR/runs/<name>/         one run folder per run (store/run_folder.h), whose own lock is
//                            held while a process trains it: no run is trained twice
//   DIR/status/<name>.json   how the run last ended: done (with its peak memory) or failed (why)
//   DIR/summary.csv, .json   one row per run, written at the end (or by `sweep merge`)
//
// A run is complete when its folder holds summary.json; anything else is (re)done: resumed from
// its checkpoint, or restarted when there is none. Results never depend on which process
// trains a run or in which order: a run's seed comes from the grid alone.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "store/folder_kind.h"
#include "store/sweep_grid.h"

namespace crawlerlab {

// Refuses, with InputError naming `option`, a `dir` that is neither missing, empty, nor a
// folder of `kind` (sweep or reproduce), and one that holds a run of `g` with another
// configuration (naming the first field that differs). Writes nothing.
void check_sweep_folder(const std::filesystem::path& dir, const SweepGrid& g, FolderKind kind, const std::string& option);
// Creates DIR, its folders runs/ and status/ and the marker of `kind`, and returns what it
// made (for undo_made); on failure removes it again and throws InputError naming `option`.
std::vector<std::filesystem::path> make_sweep_folders(const std::filesystem::path& dir, FolderKind kind,
                                                      const std::string& option);
// Removes the paths make_sweep_folders made.
void undo_made(const std::vector<std::filesystem::path>& made);
// Creates DIR, its folders and DIR/grid.toml (`grid_text`); throws InputError naming `option`.
void prepare_sweep_dir(const std::filesystem::path& dir, std::string_view grid_text, const std::string& option = "--out");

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

// Where the sweep stands on disk.
struct SweepCounts {
  int total = 0, done = 0, failed = 0, missing = 0;
  int failed_memory = 0;  // of the failed: their Q tables outgrew max_table_gb
};
// Whether a failed run's error says its Q tables outgrew max_table_gb (up front or while training).
bool is_memory_failure(const std::string& error);
// The error that DIR/status/<name>.json records for a failed run; "" when it records no
// failure, or is missing or unreadable.
std::string recorded_error(const std::filesystem::path& dir, const std::string& name);
// Counts the runs of `g` that `dir` holds complete, failed, or neither yet.
SweepCounts count_sweep(const std::filesystem::path& dir, const SweepGrid& g);
// Writes DIR/summary.csv and DIR/summary.json (one row per run of `g`, in grid order) and
// returns the counts. The last two CSV columns, wall_seconds and peak_memory_mb, are the only
// ones that differ between two sweeps of the same grid.
SweepCounts write_sweep_summary(const std::filesystem::path& dir, const SweepGrid& g);
// The summary.json document of `dir` as it stands.
nlohmann::json sweep_summary_json(const std::filesystem::path& dir, const SweepGrid& g);

// Progress of one invocation: counts, and an ETA from the runs it trained so far.
class SweepTally {
 public:
  // Tracks the runs `mine` of `g` (the ones this invocation is to do).
  SweepTally(const SweepGrid& g, const std::vector<int>& mine);
  // Records a handed-out run and the outcome of one.
  void started(int run);
  void finished(int run, const RunOutcome& o);
  // "sweep: 3/8 runs (2 trained, 1 already complete), 0 failed, 2 running | ETA 1m05s".
  std::string line() const;
  int failed() const { return failed_; }
  int trained() const { return trained_; }
  int running() const { return running_; }
  // True once every run has been handed out: no start follows an outcome any more.
  bool all_started() const { return handed_out_ >= total_; }

 private:
  const SweepGrid& g_;
  int total_ = 0, trained_ = 0, complete_ = 0, failed_ = 0, running_ = 0, handed_out_ = 0;
  double cost_left_ = 0, cost_trained_ = 0, start_ = 0;
};

// True when an MPI launcher (mpirun, srun) started this process among several.
bool launched_by_mpi_with_peers();

}  // namespace crawlerlab
